// Shim: the LEON2 image is single-threaded; use libstdc++'s single-thread gthreads model
// instead of the POSIX one Debian's headers are configured for (newlib has no pthreads here).
#include <bits/gthr-single.h>
