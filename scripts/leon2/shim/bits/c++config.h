// Shim over Debian's libstdc++ c++config.h (configured for 32-bit SPARC Linux/glibc): the
// LEON2 image is single-threaded and links no libstdc++.a, so templates the library would
// otherwise provide pre-instantiated (extern template: std::string, ...) are instantiated
// where they are used.
#include_next <bits/c++config.h>
#undef _GLIBCXX_HAS_GTHREADS
#undef _GLIBCXX_USE_PTHREAD_RWLOCK_T
#undef _GLIBCXX_EXTERN_TEMPLATE
#define _GLIBCXX_EXTERN_TEMPLATE 0
