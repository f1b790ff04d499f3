/* Linux user-mode console and heap (qemu-sparc -cpu LEON2): system calls through `ta 0x10`
 * (number in %g1, arguments in %o0-%o2; carry set on error with the errno in %o0).
 * The heap is a static array, so brk is not needed. */
#include "leon2_rt.h"
#include "sys_variant.h"

#define NR_READ 3
#define NR_WRITE 4
#define NR_EXIT_GROUP 188
#ifndef LEON2_USER_HEAP
#define LEON2_USER_HEAP (64 << 20) /* as the bare-metal RAM: the decoded entry catalog with multipliers (29.8 MB) fits */
#endif

static char heap[LEON2_USER_HEAP] __attribute__((aligned(16)));

static long linux_syscall3(long nr, long a, long b, long c) {
  register long g1 __asm__("g1") = nr;
  register long o0 __asm__("o0") = a;
  register long o1 __asm__("o1") = b;
  register long o2 __asm__("o2") = c;
  __asm__ volatile("ta 0x10\n\t"
                   "bcc 1f\n\t"
                   "nop\n\t"
                   "sub %%g0, %%o0, %%o0\n"
                   "1:"
                   : "+r"(o0), "+r"(o1), "+r"(o2)
                   : "r"(g1)
                   : "memory", "cc");
  return o0; /* negative errno on failure */
}

void leon2_heap_bounds(char **lo, char **hi) {
  *lo = heap;
  *hi = heap + sizeof heap;
}

int leon2_write(const void *buf, int len) {
  const char *p = (const char *)buf;
  int done = 0;
  while (done < len) {
    long n = linux_syscall3(NR_WRITE, 1, (long)(p + done), len - done);
    if (n <= 0) return done ? done : -1;
    done += (int)n;
  }
  return done;
}

int leon2_read(void *buf, int len) {
  long n = linux_syscall3(NR_READ, 0, (long)buf, len);
  return n < 0 ? -1 : (int)n;
}

/* newlib's system calls (named without underscore: MISSING_SYSCALL_NAMES). */
int write(int fd, const void *buf, unsigned len) {
  long n = linux_syscall3(NR_WRITE, fd, (long)buf, (long)len);
  return n < 0 ? -1 : (int)n;
}

int read(int fd, void *buf, unsigned len) {
  long n = linux_syscall3(NR_READ, fd, (long)buf, (long)len);
  return n < 0 ? -1 : (int)n;
}

void leon2_exit_variant(int status) {
  for (;;) linux_syscall3(NR_EXIT_GROUP, status, 0, 0);
}
