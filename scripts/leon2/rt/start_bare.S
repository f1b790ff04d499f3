/* Bare-metal start-up for a LEON2 (SPARC V8, 8 register windows) at 0x40000000:
 * 256-entry trap table, window overflow/underflow handlers, reset (PSR, WIM, TBR, stack, FSR,
 * BSS), constructors, main, exit. Exit is `ta 0` with traps disabled: QEMU's LEON CPUs shut
 * the machine down on that error-mode trap. */
#define NWINDOWS 8
#define PSR_EF  0x1000
#define PSR_PIL 0x0f00
#define PSR_S   0x0080
#define PSR_ET  0x0020

#define TRAP(h)  sethi %hi(h), %l4; jmpl %l4 + %lo(h), %g0; rd %psr, %l0; nop
#define BAD      TRAP(leon2_bad_trap)

        .section .text.traptable, "ax"
        .align  4096
        .global leon2_trap_table
leon2_trap_table:
        TRAP(leon2_reset)               /* 0x00 reset */
        BAD; BAD; BAD; BAD              /* 0x01-0x04 */
        TRAP(leon2_window_overflow)     /* 0x05 */
        TRAP(leon2_window_underflow)    /* 0x06 */
        .rept 0x80 - 7
        BAD
        .endr
        TRAP(leon2_trap_exit)           /* 0x80: ta 0 */
        .rept 0x100 - 0x81
        BAD
        .endr

        .text
        .global leon2_reset
leon2_reset:
        /* Supervisor, traps disabled, interrupts masked, FPU enabled, CWP = 0. */
        set     PSR_EF | PSR_PIL | PSR_S, %g1
        wr      %g1, %psr
        nop; nop; nop
        /* The start-up assumes 8 windows: the implemented WIM bits must be 0xff. */
        mov     -1, %g1
        wr      %g1, %wim
        nop; nop; nop
        rd      %wim, %g1
        cmp     %g1, 0xff
        bne     leon2_halt
        nop
        mov     2, %g1                  /* window 1 invalid: CWP 0 is the outermost frame */
        wr      %g1, %wim
        set     leon2_trap_table, %g1
        wr      %g1, %tbr
        nop; nop; nop
        set     __stack_top, %sp
        andn    %sp, 7, %sp
        sub     %sp, 96, %sp
        mov     %g0, %fp
        set     leon2_fsr_init, %g1     /* round to nearest, no FP traps */
        ld      [%g1], %fsr
        /* Clear .bss. */
        set     __bss_start, %g2
        set     __bss_end, %g3
1:      cmp     %g2, %g3
        bgeu    2f
        nop
        st      %g0, [%g2]
        ba      1b
        add     %g2, 4, %g2
2:      /* Enable traps (interrupts stay masked by PIL 15). */
        set     PSR_EF | PSR_PIL | PSR_S | PSR_ET, %g1
        wr      %g1, %psr
        nop; nop; nop
        call    leon2_bare_init
        nop
        call    __libc_init_array
        nop
        mov     0, %o0
        call    main
        mov     0, %o1
        call    exit
        nop

/* Window overflow: save the window after the trap window to its stack, rotate WIM right. */
leon2_window_overflow:
        mov     %wim, %l3
        mov     %g1, %l7
        srl     %l3, 1, %g1
        sll     %l3, NWINDOWS - 1, %l4
        or      %l4, %g1, %g1
        save
        mov     %g1, %wim
        nop; nop; nop
        std     %l0, [%sp + 0]
        std     %l2, [%sp + 8]
        std     %l4, [%sp + 16]
        std     %l6, [%sp + 24]
        std     %i0, [%sp + 32]
        std     %i2, [%sp + 40]
        std     %i4, [%sp + 48]
        std     %i6, [%sp + 56]
        restore
        mov     %l7, %g1
        jmp     %l1                     /* re-execute the save */
        rett    %l2

/* Window underflow: rotate WIM left, reload the window two above the trap window. */
leon2_window_underflow:
        mov     %wim, %l3
        sll     %l3, 1, %l4
        srl     %l3, NWINDOWS - 1, %l5
        or      %l5, %l4, %l5
        mov     %l5, %wim
        nop; nop; nop
        restore
        restore
        ldd     [%sp + 0], %l0
        ldd     [%sp + 8], %l2
        ldd     [%sp + 16], %l4
        ldd     [%sp + 24], %l6
        ldd     [%sp + 32], %i0
        ldd     [%sp + 40], %i2
        ldd     [%sp + 48], %i4
        ldd     [%sp + 56], %i6
        save
        save
        jmp     %l1                     /* re-execute the restore */
        rett    %l2

/* An unexpected trap: report its type on the UART and stop (trap type in %g1 for a debugger). */
leon2_bad_trap:
        rd      %tbr, %g1
        srl     %g1, 4, %o0
        and     %o0, 0xff, %o0
        mov     %l1, %o1
        call    leon2_report_trap       /* does not return */
        nop

/* `ta 0` from leon2_halt (traps disabled): the handler only runs if traps were enabled. */
leon2_trap_exit:
        ba      leon2_halt
        nop

        .global leon2_halt
leon2_halt:
        rd      %psr, %g1
        andn    %g1, PSR_ET, %g1
        wr      %g1, %psr
        nop; nop; nop
        ta      0                       /* error mode: QEMU shuts down */
        ba      leon2_halt
        nop

        .section .rodata
        .align  4
leon2_fsr_init:
        .word   0

/* No executable stack (the linker warns of an object without this note). */
        .section .note.GNU-stack, "", @progbits
