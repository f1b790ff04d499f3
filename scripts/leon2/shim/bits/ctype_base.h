// Shim: libstdc++'s ctype masks on newlib's <ctype.h> classes (_U, _L, _N, ...) instead of
// glibc's _IS* bits.
#pragma GCC system_header
#include <ctype.h>

namespace std _GLIBCXX_VISIBILITY(default) {
_GLIBCXX_BEGIN_NAMESPACE_VERSION
struct ctype_base {
  typedef const int *__to_type;
  typedef char mask;
  static const mask upper = _U;
  static const mask lower = _L;
  static const mask alpha = _U | _L;
  static const mask digit = _N;
  static const mask xdigit = _X | _N;
  static const mask space = _S;
  static const mask print = _P | _U | _L | _N | _B;
  static const mask graph = _P | _U | _L | _N;
  static const mask cntrl = _C;
  static const mask punct = _P;
  static const mask alnum = _U | _L | _N;
#if __cplusplus >= 201103L
  static const mask blank = space;
#endif
};
_GLIBCXX_END_NAMESPACE_VERSION
}  // namespace std
