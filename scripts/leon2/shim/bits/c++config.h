// Shim over Debian's libstdc++ c++config.h (configured for 32-bit SPARC Linux/glibc): the
// LEON2 image is single-threaded and links no libstdc++.a.
#include_next <bits/c++config.h>
#undef _GLIBCXX_HAS_GTHREADS
#undef _GLIBCXX_USE_PTHREAD_RWLOCK_T
