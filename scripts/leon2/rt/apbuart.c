/* GRLIB APBUART driver, polled. Registers: data +0, status +4, control +8.
 * The receiver drops incoming bytes until the receive enable (control bit 0) is set, so the
 * host must wait for the guest's first output (a ready message) before sending. */
#include "apbuart.h"
#include <stdint.h>

#define APBUART_BASE 0x80000100u
#define REG(off) (*(volatile uint32_t *)(APBUART_BASE + (off)))
#define STATUS_DR 0x1u /* receive data ready */
#define STATUS_TE 0x4u /* transmitter FIFO/holding register empty */
#define CTRL_RE 0x1u
#define CTRL_TE 0x2u

void apbuart_init(void) { REG(8) = CTRL_RE | CTRL_TE; }

void apbuart_putc(char c) {
  while ((REG(4) & STATUS_TE) == 0) {
  }
  REG(0) = (uint8_t)c;
}

char apbuart_getc(void) {
  while ((REG(4) & STATUS_DR) == 0) {
  }
  return (char)(REG(0) & 0xffu);
}
