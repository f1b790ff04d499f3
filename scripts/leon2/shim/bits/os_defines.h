// Shim for Debian's libstdc++ headers (configured for Linux/glibc) on newlib: replaces the
// GNU/Linux os_defines.h, which includes glibc's <features.h>. Nothing OS-specific is needed.
#ifndef _GLIBCXX_OS_DEFINES
#define _GLIBCXX_OS_DEFINES 1
#define __NO_CTYPE 1
#endif
