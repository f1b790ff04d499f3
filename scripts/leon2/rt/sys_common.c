/* newlib system-call layer common to both variants: heap (sbrk), exit and the stubs of a
 * single-process system with a console only. Console I/O (read, write) is per variant. */
#include <errno.h>
#include <stddef.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/times.h>

#include "sys_variant.h"

#undef errno
extern int errno;

void *sbrk(ptrdiff_t incr) {
  static char *brk;
  char *lo, *hi, *old;
  leon2_heap_bounds(&lo, &hi);
  if (!brk) brk = lo;
  if (incr > hi - brk || incr < lo - brk) {
    errno = ENOMEM;
    return (void *)-1;
  }
  old = brk;
  brk += incr;
  return old;
}

void _exit(int status) { leon2_exit_variant(status); }

int close(int fd) { (void)fd; return 0; }
int isatty(int fd) { return fd >= 0 && fd <= 2; }
int fstat(int fd, struct stat *st) {
  (void)fd;
  st->st_mode = S_IFCHR;
  return 0;
}
int stat(const char *path, struct stat *st) { (void)path; (void)st; errno = ENOENT; return -1; }
long lseek(int fd, long off, int whence) { (void)fd; (void)off; (void)whence; errno = ESPIPE; return -1; }
int open(const char *path, int flags, ...) { (void)path; (void)flags; errno = ENOENT; return -1; }
int unlink(const char *path) { (void)path; errno = ENOENT; return -1; }
int getpid(void) { return 1; }
int kill(int pid, int sig) { (void)pid; (void)sig; errno = EINVAL; return -1; }
int gettimeofday(struct timeval *tv, void *tz) {
  (void)tz;
  tv->tv_sec = 0;
  tv->tv_usec = 0;
  return 0;
}
clock_t times(struct tms *t) { (void)t; return (clock_t)-1; }

/* newlib is configured with HAVE_INIT_FINI: constructors run from .init_array only. */
void _init(void) {}
void _fini(void) {}
