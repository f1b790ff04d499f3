/* LEON2 bare-metal image: everything in RAM at 0x40000000 (64 MiB), trap table first.
 * Heap from the end of .bss up to the stack reserve at the top of RAM. */
OUTPUT_FORMAT("elf32-sparc")
OUTPUT_ARCH(sparc)
ENTRY(leon2_trap_table)
MEMORY { ram (rwx) : ORIGIN = 0x40000000, LENGTH = 64M }
/* One loadable segment without the ELF headers in it: the trap table is the first word of RAM. */
PHDRS { image PT_LOAD; }
__stack_size = 1M;
SECTIONS
{
  .text : {
    KEEP(*(.text.traptable))
    *(.text .text.* .gnu.linkonce.t.*)
    KEEP(*(.init)) KEEP(*(.fini))
  } > ram :image
  .rodata : { *(.rodata .rodata.* .gnu.linkonce.r.*) } > ram
  .preinit_array : { PROVIDE_HIDDEN(__preinit_array_start = .); KEEP(*(.preinit_array))
                     PROVIDE_HIDDEN(__preinit_array_end = .); } > ram
  .init_array : { PROVIDE_HIDDEN(__init_array_start = .);
                  KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*) SORT_BY_INIT_PRIORITY(.ctors.*)))
                  KEEP(*(.init_array .ctors)) PROVIDE_HIDDEN(__init_array_end = .); } > ram
  .fini_array : { PROVIDE_HIDDEN(__fini_array_start = .);
                  KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*) SORT_BY_INIT_PRIORITY(.dtors.*)))
                  KEEP(*(.fini_array .dtors)) PROVIDE_HIDDEN(__fini_array_end = .); } > ram
  .data : { *(.data .data.* .gnu.linkonce.d.*) *(.sdata .sdata.*) } > ram
  .bss (NOLOAD) : ALIGN(8) {
    __bss_start = .;
    *(.sbss .sbss.* .bss .bss.* .gnu.linkonce.b.*) *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > ram
  __heap_start = ALIGN(16);
  __stack_top = ORIGIN(ram) + LENGTH(ram);
  __heap_end = __stack_top - __stack_size;
  /DISCARD/ : { *(.note .note.*) *(.comment) *(.eh_frame) }
}
