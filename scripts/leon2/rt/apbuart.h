/* GRLIB APBUART (leon3_generic: 0x80000100), polled. */
#ifndef LEON2_APBUART_H
#define LEON2_APBUART_H
void apbuart_init(void);
void apbuart_putc(char c);
char apbuart_getc(void);
#endif
