/* Pure SPARC V8 replacements for the libgcc helpers that Debian ships as V9 (V8+) code.
 * Linked before libgcc.a. Only 32-bit multiply/divide instructions (umul, udiv) and 64-bit
 * add/sub/shift/compare (which GCC open-codes on V8) are used, so no helper calls itself.
 * Results are those of the C operators they implement: truncating division, round-to-nearest
 * conversions to floating point, truncating conversions to integers.
 * With -DLEON2_HOST_TEST the names get a leon2_ prefix so that a host test can compare them
 * against the host's native operators. */
#include <stdint.h>

#ifdef LEON2_HOST_TEST
#define H(name) leon2_##name
#else
#define H(name) name
#endif

typedef uint64_t u64;
typedef int64_t i64;
typedef uint32_t u32;
typedef int32_t i32;

#define TWO32 4294967296.0
#define TWO31 2147483648.0

static int clz32(u32 x) {
  int n = 0;
  if (x == 0) return 32;
  if ((x & 0xffff0000u) == 0) { n += 16; x <<= 16; }
  if ((x & 0xff000000u) == 0) { n += 8; x <<= 8; }
  if ((x & 0xf0000000u) == 0) { n += 4; x <<= 4; }
  if ((x & 0xc0000000u) == 0) { n += 2; x <<= 2; }
  if ((x & 0x80000000u) == 0) { n += 1; }
  return n;
}

static int clz64(u64 x) {
  u32 hi = (u32)(x >> 32);
  return hi ? clz32(hi) : 32 + clz32((u32)x);
}

static int ctz32(u32 x) { return x ? 31 - clz32(x & (0u - x)) : 32; }

/* ---- counting bits ---- */
int H(__clzsi2)(u32 x) { return clz32(x); }
int H(__clzdi2)(u64 x) { return clz64(x); }
int H(__ctzsi2)(u32 x) { return ctz32(x); }
int H(__ctzdi2)(u64 x) { return (u32)x ? ctz32((u32)x) : 32 + ctz32((u32)(x >> 32)); }
int H(__ffssi2)(u32 x) { return x ? ctz32(x) + 1 : 0; }
int H(__ffsdi2)(u64 x) { return x ? H(__ctzdi2)(x) + 1 : 0; }
int H(__popcountsi2)(u32 x) {
  x = x - ((x >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0fu;
  return (int)((x + (x >> 8) + (x >> 16) + (x >> 24)) & 0x3fu);
}
int H(__popcountdi2)(u64 x) { return H(__popcountsi2)((u32)x) + H(__popcountsi2)((u32)(x >> 32)); }
u32 H(__bswapsi2)(u32 x) {
  return (x >> 24) | ((x >> 8) & 0xff00u) | ((x << 8) & 0xff0000u) | (x << 24);
}
u64 H(__bswapdi2)(u64 x) {
  return ((u64)H(__bswapsi2)((u32)x) << 32) | H(__bswapsi2)((u32)(x >> 32));
}

/* ---- 64-bit shifts, negation, comparison (word operations) ---- */
u64 H(__ashldi3)(u64 a, int b) {
  u32 hi = (u32)(a >> 32), lo = (u32)a;
  if (b == 0) return a;
  if (b >= 32) return (u64)(lo << (b - 32)) << 32;
  return ((u64)((hi << b) | (lo >> (32 - b))) << 32) | (u32)(lo << b);
}
u64 H(__lshrdi3)(u64 a, int b) {
  u32 hi = (u32)(a >> 32), lo = (u32)a;
  if (b == 0) return a;
  if (b >= 32) return hi >> (b - 32);
  return ((u64)(hi >> b) << 32) | ((lo >> b) | (hi << (32 - b)));
}
i64 H(__ashrdi3)(i64 a, int b) {
  i32 hi = (i32)((u64)a >> 32);
  u32 lo = (u32)a;
  if (b == 0) return a;
  if (b >= 32) return (i64)(hi >> (b - 32)); /* arithmetic shift of a signed word */
  return (i64)(((u64)(u32)(hi >> b) << 32) | ((lo >> b) | ((u32)hi << (32 - b))));
}
i64 H(__negdi2)(i64 a) { return (i64)(0 - (u64)a); }
int H(__cmpdi2)(i64 a, i64 b) { return a < b ? 0 : a > b ? 2 : 1; }
int H(__ucmpdi2)(u64 a, u64 b) { return a < b ? 0 : a > b ? 2 : 1; }

/* ---- 64-bit multiply and divide ---- */
i64 H(__muldi3)(i64 a, i64 b) {
  u32 al = (u32)a, ah = (u32)((u64)a >> 32), bl = (u32)b, bh = (u32)((u64)b >> 32);
  u64 low = (u64)al * bl; /* umul: 32x32 -> 64 */
  u32 cross = al * bh + ah * bl;
  return (i64)(low + ((u64)cross << 32));
}

u64 H(__udivmoddi4)(u64 n, u64 d, u64 *rem) {
  u64 q = 0;
  int shift;
  if (d == 0) { /* like the udiv instruction: trap (division_by_zero) */
    volatile u32 zero = 0;
    return (u32)n / zero;
  }
  if ((n >> 32) == 0 && (d >> 32) == 0) {
    u32 q32 = (u32)n / (u32)d;
    if (rem) *rem = (u32)n - q32 * (u32)d;
    return q32;
  }
  if (d > n) {
    if (rem) *rem = n;
    return 0;
  }
  shift = clz64(d) - clz64(n);
  d <<= shift;
  for (; shift >= 0; shift--) {
    q <<= 1;
    if (n >= d) { n -= d; q |= 1; }
    d >>= 1;
  }
  if (rem) *rem = n;
  return q;
}
u64 H(__udivdi3)(u64 n, u64 d) { return H(__udivmoddi4)(n, d, 0); }
u64 H(__umoddi3)(u64 n, u64 d) { u64 r; H(__udivmoddi4)(n, d, &r); return r; }
static u64 uabs64(i64 a) { return a < 0 ? 0 - (u64)a : (u64)a; }
i64 H(__divdi3)(i64 a, i64 b) {
  u64 q = H(__udivmoddi4)(uabs64(a), uabs64(b), 0);
  return (a < 0) != (b < 0) ? (i64)(0 - q) : (i64)q;
}
i64 H(__moddi3)(i64 a, i64 b) {
  u64 r;
  H(__udivmoddi4)(uabs64(a), uabs64(b), &r);
  return a < 0 ? (i64)(0 - r) : (i64)r;
}
i64 H(__divmoddi4)(i64 a, i64 b, i64 *rem) {
  i64 q = H(__divdi3)(a, b);
  if (rem) *rem = a - (i64)H(__muldi3)(q, b);
  return q;
}

/* ---- integer <-> floating point ---- */
static double u32_to_double(u32 x) { return (double)(i32)(x ^ 0x80000000u) + TWO31; } /* exact */
u32 H(__fixunsdfsi)(double x) {
  if (x >= TWO31) return (u32)(i32)(x - TWO31) + 0x80000000u;
  return (u32)(i32)x;
}
u32 H(__fixunssfsi)(float x) { return H(__fixunsdfsi)((double)x); }
/* Both terms are exact doubles, so the one rounding of the addition is the correct one. */
double H(__floatundidf)(u64 a) { return u32_to_double((u32)(a >> 32)) * TWO32 + u32_to_double((u32)a); }
double H(__floatdidf)(i64 a) { return (double)(i32)((u64)a >> 32) * TWO32 + u32_to_double((u32)a); }
/* To float without double rounding: keep at most 53 bits and a sticky bit, then round once. */
static float u64_to_float(u64 a) {
  int s = 0;
  double d;
  if (a >> 53) {
    s = 11 - clz64(a);
    a = (a >> s) | ((a & (((u64)1 << s) - 1)) != 0);
  }
  d = H(__floatundidf)(a);
  while (s-- > 0) d *= 2.0; /* exact */
  return (float)d;
}
float H(__floatundisf)(u64 a) { return u64_to_float(a); }
float H(__floatdisf)(i64 a) { return a < 0 ? -u64_to_float(0 - (u64)a) : u64_to_float((u64)a); }
/* Truncation: the high word is trunc(x / 2^32); the remainder x - h 2^32 is exact. */
u64 H(__fixunsdfdi)(double x) {
  u32 h;
  if (!(x >= 1.0)) return 0;
  if (x < TWO32) return H(__fixunsdfsi)(x);
  h = H(__fixunsdfsi)(x * (1.0 / TWO32));
  return ((u64)h << 32) | H(__fixunsdfsi)(x - u32_to_double(h) * TWO32);
}
i64 H(__fixdfdi)(double x) { return x < 0 ? (i64)(0 - H(__fixunsdfdi)(-x)) : (i64)H(__fixunsdfdi)(x); }
u64 H(__fixunssfdi)(float x) { return H(__fixunsdfdi)((double)x); }
i64 H(__fixsfdi)(float x) { return H(__fixdfdi)((double)x); }

/* ---- integer powers (__builtin_powi): square and multiply, the order libgcc uses ---- */
double H(__powidf2)(double x, int m) {
  u32 n = m < 0 ? 0u - (u32)m : (u32)m;
  double y = (n & 1) ? x : 1.0;
  while (n >>= 1) {
    x = x * x;
    if (n & 1) y = y * x;
  }
  return m < 0 ? 1.0 / y : y;
}
float H(__powisf2)(float x, int m) {
  u32 n = m < 0 ? 0u - (u32)m : (u32)m;
  float y = (n & 1) ? x : 1.0f;
  while (n >>= 1) {
    x = x * x;
    if (n & 1) y = y * x;
  }
  return m < 0 ? 1.0f / y : y;
}
