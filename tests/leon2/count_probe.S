/* leon2_count_probe(n): a loop whose instruction mix is known exactly, for checking the
 * instruction-counting plugin. Each iteration executes one each of faddd, fmuld, fdivd,
 * fsqrtd, ld, st, bne (branch) and two "other" (subcc, and nop in the delay slot). */
        .text
        .align  4
        .global leon2_count_probe
        .type   leon2_count_probe, #function
leon2_count_probe:
        save    %sp, -104, %sp
        add     %fp, -8, %l0            /* a scratch word in this frame */
        st      %g0, [%l0]
        mov     %i0, %l1
1:      faddd   %f0, %f2, %f4
        fmuld   %f0, %f2, %f6
        fdivd   %f0, %f2, %f8
        fsqrtd  %f2, %f10
        ld      [%l0], %l2
        st      %l2, [%l0]
        subcc   %l1, 1, %l1
        bne     1b
        nop
        ret
        restore
        .size   leon2_count_probe, .-leon2_count_probe
