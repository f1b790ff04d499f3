/* LEON2 run-time interface shared by the bare-metal and the user-mode (qemu-sparc) variants.
 * On a host build the markers are ordinary (empty, non-inlined) functions. */
#ifndef LEON2_RT_H
#define LEON2_RT_H
#ifdef __cplusplus
extern "C" {
#endif

/* Marker functions: the instruction-counting QEMU plugin counts the instructions executed
 * between a hit of leon2_mark_begin and the next hit of leon2_mark_end (symbol addresses are
 * passed to the plugin). Bracket each measured call with them. */
void leon2_mark_begin(void);
void leon2_mark_end(void);

/* Raw output/input on the console (APBUART in bare metal, fd 1 / fd 0 in user mode). */
int leon2_write(const void *buf, int len);
int leon2_read(void *buf, int len); /* blocks for at least one byte; 0 on end of input */

#ifdef __cplusplus
}
#endif
#endif
