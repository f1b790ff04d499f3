/* Marker functions for the instruction-counting plugin (see leon2_rt.h). Kept out of line and
 * distinct: the compiler must neither inline, merge nor drop them. */
#include "leon2_rt.h"

__attribute__((noinline, used)) void leon2_mark_begin(void) { __asm__ volatile("" ::: "memory"); }
__attribute__((noinline, used)) void leon2_mark_end(void) { __asm__ volatile("nop" ::: "memory"); }
