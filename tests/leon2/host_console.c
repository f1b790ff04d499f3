/* The guest's console and heap on the host (the native build of scripts/leon2/guest/main.cpp,
 * tests of the bridge without QEMU): fd 0 / fd 1 as in user mode, the C library's heap. */
#include <unistd.h>

#include "leon2_rt.h"

static char heap_anchor;

int leon2_write(const void *buf, int len) { return (int)write(1, buf, (size_t)len); }
int leon2_read(void *buf, int len) {
  const ssize_t n = read(0, buf, (size_t)len);
  return n > 0 ? (int)n : 0;
}
void leon2_heap_bounds(char **lo, char **hi) {
  *lo = (char *)sbrk(0) > &heap_anchor ? &heap_anchor : (char *)sbrk(0);
  *hi = *lo;
}
