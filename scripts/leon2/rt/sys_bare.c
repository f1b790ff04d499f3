/* Bare-metal console and heap for newlib: stdout/stderr and stdin on the APBUART, the heap
 * between the end of .bss and the stack reserve (linker script symbols). */
#include "apbuart.h"
#include "leon2_rt.h"
#include "sys_variant.h"

extern char __heap_start[], __heap_end[];
void leon2_halt(void) __attribute__((noreturn));

void leon2_bare_init(void) { apbuart_init(); }

void leon2_heap_bounds(char **lo, char **hi) {
  *lo = __heap_start;
  *hi = __heap_end;
}

int leon2_write(const void *buf, int len) {
  const char *p = (const char *)buf;
  for (int i = 0; i < len; i++) apbuart_putc(p[i]);
  return len;
}

int leon2_read(void *buf, int len) {
  char *p = (char *)buf;
  if (len <= 0) return 0;
  p[0] = apbuart_getc(); /* the UART has no end of input */
  return 1;
}

/* newlib's system calls (named without underscore: MISSING_SYSCALL_NAMES): every stream is
 * the UART. */
int write(int fd, const void *buf, unsigned len) {
  (void)fd;
  return leon2_write(buf, (int)len);
}

int read(int fd, void *buf, unsigned len) {
  (void)fd;
  return leon2_read(buf, (int)len);
}

static void put_hex(unsigned v, int digits) {
  for (int i = digits - 1; i >= 0; i--) apbuart_putc("0123456789abcdef"[(v >> (4 * i)) & 0xf]);
}

void leon2_report_trap(unsigned tt, unsigned pc) {
  leon2_write("\nleon2: unexpected trap 0x", 26);
  put_hex(tt, 2);
  leon2_write(" at pc 0x", 9);
  put_hex(pc, 8);
  leon2_write("\n", 1);
  leon2_exit_variant(128 + (int)tt);
}

void leon2_exit_variant(int status) {
  /* QEMU does not pass a guest exit status out of system mode: print it. */
  char msg[] = "\nleon2: exit 000\n";
  unsigned s = (unsigned)status & 0xffu;
  msg[13] = (char)('0' + s / 100);
  msg[14] = (char)('0' + s / 10 % 10);
  msg[15] = (char)('0' + s % 10);
  leon2_write(msg, (int)sizeof msg - 1);
  leon2_halt();
}
