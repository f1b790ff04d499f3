/* Instruction classes of the SPARC V8 cycle model (docs/leon2.md) and the decoder that maps a
 * 32-bit instruction word to its class. Shared by the QEMU plugin and its host test. */
#ifndef LEON2_SPARC_CLASS_H
#define LEON2_SPARC_CLASS_H
#include <stdint.h>

enum sparc_class {
  SC_LOAD,     /* ld, ldub, ldsh, ldf, ... (single word or less) */
  SC_LOAD_D,   /* ldd, lddf */
  SC_STORE,    /* st, stb, sth, stf, stfsr */
  SC_STORE_D,  /* std, stdf */
  SC_BRANCH,   /* bicc, fbfcc, cbccc, call */
  SC_JUMP,     /* jmpl (ret, retl), rett */
  SC_IMUL,     /* umul, smul (cc) */
  SC_IDIV,     /* udiv, sdiv (cc) */
  SC_FADD,     /* fadd, fsub (s, d) */
  SC_FMUL,     /* fmul (s, d), fsmuld */
  SC_FDIV_S,   /* fdivs */
  SC_FDIV_D,   /* fdivd */
  SC_FSQRT_S,  /* fsqrts */
  SC_FSQRT_D,  /* fsqrtd */
  SC_FOTHER,   /* fmov, fneg, fabs, conversions, fcmp */
  SC_ATOMIC,   /* ldstub, swap */
  SC_OTHER,    /* integer ALU, sethi, save/restore, ticc, rd/wr state registers, ... */
  SC_COUNT
};

static const char *const sparc_class_names[SC_COUNT] = {
    "load", "load_d", "store", "store_d", "branch", "jump", "imul", "idiv", "fadd",
    "fmul", "fdiv_s", "fdiv_d", "fsqrt_s", "fsqrt_d", "fother", "atomic", "other"};

static inline enum sparc_class sparc_classify(uint32_t w) {
  uint32_t op = w >> 30, op3 = (w >> 19) & 0x3f;
  if (op == 1) return SC_BRANCH; /* call */
  if (op == 0) {
    uint32_t op2 = (w >> 22) & 7;
    return (op2 == 2 || op2 == 6 || op2 == 7) ? SC_BRANCH : SC_OTHER;
  }
  if (op == 2) {
    switch (op3) {
      case 0x0a: case 0x0b: case 0x1a: case 0x1b: return SC_IMUL;
      case 0x0e: case 0x0f: case 0x1e: case 0x1f: return SC_IDIV;
      case 0x38: case 0x39: return SC_JUMP;
      case 0x34: { /* FPop1 */
        uint32_t opf = (w >> 5) & 0x1ff;
        switch (opf) {
          case 0x41: case 0x42: case 0x45: case 0x46: return SC_FADD;
          case 0x49: case 0x4a: case 0x69: return SC_FMUL;
          case 0x4d: return SC_FDIV_S;
          case 0x4e: return SC_FDIV_D;
          case 0x29: return SC_FSQRT_S;
          case 0x2a: return SC_FSQRT_D;
          default: return SC_FOTHER;
        }
      }
      case 0x35: return SC_FOTHER; /* FPop2: fcmp */
      default: return SC_OTHER;
    }
  }
  /* op == 3: memory */
  switch (op3) {
    case 0x03: case 0x13: case 0x23: case 0x33: return SC_LOAD_D;
    case 0x07: case 0x17: case 0x26: case 0x27: case 0x36: case 0x37: return SC_STORE_D;
    case 0x0d: case 0x0f: case 0x1d: case 0x1f: return SC_ATOMIC;
    default: return (op3 & 0x04) ? SC_STORE : SC_LOAD;
  }
}
#endif
