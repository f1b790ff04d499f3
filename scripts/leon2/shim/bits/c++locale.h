// Shim: libstdc++'s "generic" C locale model for newlib (Debian's headers use the GNU model,
// built on glibc's __locale_t). Only declarations: the image links no libstdc++ locale code.
#ifndef _GLIBCXX_CXX_LOCALE_H
#define _GLIBCXX_CXX_LOCALE_H 1
#pragma GCC system_header

#include <clocale>
#include <cstdarg>
#include <cstdio>

#define _GLIBCXX_C_LOCALE_GNU 0
#define _GLIBCXX_NUM_CATEGORIES 0

namespace std _GLIBCXX_VISIBILITY(default) {
_GLIBCXX_BEGIN_NAMESPACE_VERSION
typedef int *__c_locale;

// Formats __v with __fmt (the C locale: newlib has only that one).
inline int __convert_from_v(const __c_locale &, char *__out, const int __size, const char *__fmt, ...) {
  va_list __args;
  va_start(__args, __fmt);
  const int __ret = __builtin_vsnprintf(__out, __size, __fmt, __args);
  va_end(__args);
  return __ret;
}
_GLIBCXX_END_NAMESPACE_VERSION
}  // namespace std
#endif
