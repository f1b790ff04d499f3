/* What each run-time variant (bare metal, Linux user mode) supplies to sys_common.c. */
#ifndef LEON2_SYS_VARIANT_H
#define LEON2_SYS_VARIANT_H
void leon2_heap_bounds(char **lo, char **hi);
void leon2_exit_variant(int status) __attribute__((noreturn));
#endif
