/* Entry of the Linux user-mode variant (qemu-sparc -cpu LEON2): the kernel (QEMU) handles the
 * register windows; %sp points at a 64-byte save area, then argc, argv. */
        .text
        .global _start
_start:
        mov     %g0, %fp
        ld      [%sp + 64], %l0         /* argc */
        add     %sp, 68, %l1            /* argv */
        sub     %sp, 32, %sp            /* room for main's outgoing argument words */
        call    __libc_init_array
        nop
        mov     %l0, %o0
        call    main
        mov     %l1, %o1
        call    exit
        nop

/* No executable stack (the linker warns of an object without this note). */
        .section .note.GNU-stack, "", @progbits
