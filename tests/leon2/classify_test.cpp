// The plugin's SPARC V8 instruction classifier against encodings produced by the cross
// assembler (sparc64-linux-gnu-as --32 -Av8; the disassembly is in the comment of each line).
#include <gtest/gtest.h>

#include "sparc_class.h"

namespace {

struct Case {
  std::uint32_t word;
  sparc_class cls;
  const char *asm_text;
};

const Case kCases[] = {
    {0xd2020000, SC_LOAD, "ld [%o0], %o1"},
    {0xd20a2001, SC_LOAD, "ldub [%o0+1], %o1"},
    {0xd2522002, SC_LOAD, "ldsh [%o0+2], %o1"},
    {0xc3020000, SC_LOAD, "ld [%o0], %f1"},
    {0xd41a0000, SC_LOAD_D, "ldd [%o0], %o2"},
    {0xc51a0000, SC_LOAD_D, "ldd [%o0], %f2"},
    {0xd2220000, SC_STORE, "st %o1, [%o0]"},
    {0xd22a0000, SC_STORE, "stb %o1, [%o0]"},
    {0xc3220000, SC_STORE, "st %f1, [%o0]"},
    {0xd43a0000, SC_STORE_D, "std %o2, [%o0]"},
    {0xc53a0000, SC_STORE_D, "std %f2, [%o0]"},
    {0xd26a0000, SC_ATOMIC, "ldstub [%o0], %o1"},
    {0xd27a0000, SC_ATOMIC, "swap [%o0], %o1"},
    {0x40000010, SC_BRANCH, "call .+64 (op 1)"},
    {0x12800000, SC_BRANCH, "bne"},
    {0x09800000, SC_BRANCH, "fbl"},
    {0x81c3e008, SC_JUMP, "retl (jmpl %o7+8, %g0)"},
    {0x9fc02000, SC_JUMP, "call %g0 (jmpl %g0, %o7)"},
    {0x94520009, SC_IMUL, "umul %o0, %o1, %o2"},
    {0x94da0009, SC_IMUL, "smulcc %o0, %o1, %o2"},
    {0x94720009, SC_IDIV, "udiv %o0, %o1, %o2"},
    {0x94fa0009, SC_IDIV, "sdivcc %o0, %o1, %o2"},
    {0x89a00842, SC_FADD, "faddd %f0, %f2, %f4"},
    {0x85a008a1, SC_FADD, "fsubs %f0, %f1, %f2"},
    {0x89a00942, SC_FMUL, "fmuld %f0, %f2, %f4"},
    {0x85a00d21, SC_FMUL, "fsmuld %f0, %f1, %f2"},
    {0x85a009a1, SC_FDIV_S, "fdivs %f0, %f1, %f2"},
    {0x89a009c2, SC_FDIV_D, "fdivd %f0, %f2, %f4"},
    {0x83a00520, SC_FSQRT_S, "fsqrts %f0, %f1"},
    {0x85a00540, SC_FSQRT_D, "fsqrtd %f0, %f2"},
    {0x85a01900, SC_FOTHER, "fitod %f0, %f2"},
    {0x83a00020, SC_FOTHER, "fmovs %f0, %f1"},
    {0x81a80a42, SC_FOTHER, "fcmpd %f0, %f2"},
    {0x94020009, SC_OTHER, "add %o0, %o1, %o2"},
    {0x03100000, SC_OTHER, "sethi %hi(0x40000000), %g1"},
    {0x9de3bfa0, SC_OTHER, "save %sp, -96, %sp"},
    {0x91d02000, SC_OTHER, "ta 0"},
    {0x01000000, SC_OTHER, "nop"},
};

TEST(Leon2Classify, AssemblerEncodings) {
  for (const Case &c : kCases)
    EXPECT_EQ(sparc_classify(c.word), c.cls) << c.asm_text << " (0x" << std::hex << c.word << ")";
}

TEST(Leon2Classify, EveryClassHasAName) {
  for (int c = 0; c < SC_COUNT; c++) ASSERT_NE(sparc_class_names[c], nullptr);
  EXPECT_STREQ(sparc_class_names[SC_FDIV_D], "fdiv_d");
  EXPECT_STREQ(sparc_class_names[SC_OTHER], "other");
}

}  // namespace
