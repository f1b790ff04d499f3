/* Boot ROM for qemu-system-sparc -M leon3_generic -cpu LEON2 (-bios): the LEON2 resets with the
 * MMU boot-mode bit set, so clear the MMU control register (ASI 0x19, address 0) first, then
 * jump to the image at the start of RAM (its trap table, whose entry 0 is the reset handler). */
        .text
        .global _start
_start:
        sta     %g0, [%g0] 0x19
        nop; nop; nop
        set     0x40000000, %g1
        jmp     %g1
        nop
