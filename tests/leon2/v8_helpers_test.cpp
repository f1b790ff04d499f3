// The V8 libgcc replacements (scripts/leon2/rt/v8_helpers.c, compiled for the host with the
// leon2_ prefix) against the host's native operators and libgcc: every result bit-identical.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

extern "C" {
std::uint64_t leon2___udivdi3(std::uint64_t, std::uint64_t);
std::uint64_t leon2___umoddi3(std::uint64_t, std::uint64_t);
std::int64_t leon2___divdi3(std::int64_t, std::int64_t);
std::int64_t leon2___moddi3(std::int64_t, std::int64_t);
std::int64_t leon2___divmoddi4(std::int64_t, std::int64_t, std::int64_t *);
std::int64_t leon2___muldi3(std::int64_t, std::int64_t);
std::uint64_t leon2___ashldi3(std::uint64_t, int);
std::uint64_t leon2___lshrdi3(std::uint64_t, int);
std::int64_t leon2___ashrdi3(std::int64_t, int);
int leon2___cmpdi2(std::int64_t, std::int64_t);
int leon2___ucmpdi2(std::uint64_t, std::uint64_t);
double leon2___floatdidf(std::int64_t);
double leon2___floatundidf(std::uint64_t);
float leon2___floatdisf(std::int64_t);
float leon2___floatundisf(std::uint64_t);
std::int64_t leon2___fixdfdi(double);
std::uint64_t leon2___fixunsdfdi(double);
std::uint32_t leon2___fixunsdfsi(double);
std::int64_t leon2___fixsfdi(float);
double leon2___powidf2(double, int);
float leon2___powisf2(float, int);
int leon2___clzsi2(std::uint32_t);
int leon2___clzdi2(std::uint64_t);
int leon2___ctzsi2(std::uint32_t);
int leon2___ffssi2(std::uint32_t);
int leon2___ffsdi2(std::uint64_t);
int leon2___popcountsi2(std::uint32_t);
int leon2___popcountdi2(std::uint64_t);
std::uint32_t leon2___bswapsi2(std::uint32_t);
std::uint64_t leon2___bswapdi2(std::uint64_t);
}

namespace {

std::uint64_t bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}
std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

// Random 64-bit values with random magnitudes (a uniform draw would almost never be small).
struct Gen {
  std::mt19937_64 rng{20261212};
  std::uint64_t u64() {
    const int width = static_cast<int>(rng() % 64) + 1;
    const std::uint64_t v = rng();
    return width == 64 ? v : v & ((std::uint64_t{1} << width) - 1);
  }
  std::int64_t i64() { return (rng() & 1) ? static_cast<std::int64_t>(u64()) : -static_cast<std::int64_t>(u64() >> 1); }
};

constexpr int kDraws = 200000;

TEST(Leon2V8Helpers, DivisionAndModulo) {
  Gen g;
  for (int k = 0; k < kDraws; k++) {
    const std::uint64_t n = g.u64(), d = g.u64() | 1;
    ASSERT_EQ(leon2___udivdi3(n, d), n / d) << n << " / " << d;
    ASSERT_EQ(leon2___umoddi3(n, d), n % d) << n << " % " << d;
    const std::int64_t a = g.i64(), b = g.i64() | 1;
    ASSERT_EQ(leon2___divdi3(a, b), a / b) << a << " / " << b;
    ASSERT_EQ(leon2___moddi3(a, b), a % b) << a << " % " << b;
    std::int64_t r = 0;
    ASSERT_EQ(leon2___divmoddi4(a, b, &r), a / b);
    ASSERT_EQ(r, a % b);
  }
  EXPECT_EQ(leon2___udivdi3(UINT64_MAX, 1), UINT64_MAX);
  EXPECT_EQ(leon2___divdi3(INT64_MIN, 1), INT64_MIN);
  EXPECT_EQ(leon2___moddi3(INT64_MIN, 3), INT64_MIN % 3);
  EXPECT_EQ(leon2___udivdi3(5, 7), 0u);
}

TEST(Leon2V8Helpers, MultiplyShiftCompare) {
  Gen g;
  for (int k = 0; k < kDraws; k++) {
    const std::int64_t a = g.i64(), b = g.i64();
    ASSERT_EQ(leon2___muldi3(a, b), static_cast<std::int64_t>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b)));
    const int s = static_cast<int>(g.rng() % 64);
    const std::uint64_t u = g.u64();
    ASSERT_EQ(leon2___ashldi3(u, s), u << s) << s;
    ASSERT_EQ(leon2___lshrdi3(u, s), u >> s) << s;
    ASSERT_EQ(leon2___ashrdi3(a, s), a >> s) << s;
    ASSERT_EQ(leon2___cmpdi2(a, b), a < b ? 0 : a > b ? 2 : 1);
    ASSERT_EQ(leon2___ucmpdi2(u, static_cast<std::uint64_t>(b)), u < static_cast<std::uint64_t>(b) ? 0 : u > static_cast<std::uint64_t>(b) ? 2 : 1);
  }
}

TEST(Leon2V8Helpers, IntegerToFloatingPointRoundsLikeTheHost) {
  Gen g;
  for (int k = 0; k < kDraws; k++) {
    const std::int64_t a = g.i64();
    const std::uint64_t u = g.u64();
    ASSERT_EQ(bits(leon2___floatdidf(a)), bits(static_cast<double>(a))) << a;
    ASSERT_EQ(bits(leon2___floatundidf(u)), bits(static_cast<double>(u))) << u;
    ASSERT_EQ(bits(leon2___floatdisf(a)), bits(static_cast<float>(a))) << a;
    ASSERT_EQ(bits(leon2___floatundisf(u)), bits(static_cast<float>(u))) << u;
  }
  // Ties and sticky bits just below the float/double precision.
  const std::uint64_t tie_d = (std::uint64_t{1} << 62) + (std::uint64_t{1} << 9);  // halfway, even
  EXPECT_EQ(bits(leon2___floatundidf(tie_d)), bits(static_cast<double>(tie_d)));
  EXPECT_EQ(bits(leon2___floatundidf(tie_d + 1)), bits(static_cast<double>(tie_d + 1)));
  const std::uint64_t tie_f = (std::uint64_t{1} << 60) + (std::uint64_t{1} << 36);
  EXPECT_EQ(bits(leon2___floatundisf(tie_f)), bits(static_cast<float>(tie_f)));
  EXPECT_EQ(bits(leon2___floatundisf(tie_f + 1)), bits(static_cast<float>(tie_f + 1)));
  EXPECT_EQ(bits(leon2___floatdidf(INT64_MIN)), bits(-9223372036854775808.0));
}

TEST(Leon2V8Helpers, FloatingPointToIntegerTruncates) {
  Gen g;
  for (int k = 0; k < kDraws; k++) {
    const double m = static_cast<double>(g.rng() >> 11) / 9007199254740992.0;  // [0, 1)
    const double x = std::ldexp(m, static_cast<int>(g.rng() % 63));           // [0, 2^62)
    ASSERT_EQ(leon2___fixdfdi(x), static_cast<std::int64_t>(x)) << x;
    ASSERT_EQ(leon2___fixdfdi(-x), static_cast<std::int64_t>(-x)) << -x;
    ASSERT_EQ(leon2___fixunsdfdi(2.0 * x), static_cast<std::uint64_t>(2.0 * x)) << 2.0 * x;
    const float f = static_cast<float>(x);
    ASSERT_EQ(leon2___fixsfdi(f), static_cast<std::int64_t>(f)) << f;
    const double y = std::ldexp(m, 32);
    ASSERT_EQ(leon2___fixunsdfsi(y), static_cast<std::uint32_t>(y)) << y;
  }
  EXPECT_EQ(leon2___fixunsdfdi(-0.5), 0u);
  EXPECT_EQ(leon2___fixdfdi(-0.999), 0);
}

TEST(Leon2V8Helpers, IntegerPowerMatchesLibgcc) {
  Gen g;
  for (int k = 0; k < 20000; k++) {
    const double x = 0.5 + static_cast<double>(g.rng() >> 11) / 9007199254740992.0;
    const int n = static_cast<int>(g.rng() % 81) - 40;
    ASSERT_EQ(bits(leon2___powidf2(x, n)), bits(__builtin_powi(x, n))) << x << "^" << n;
    const float xf = static_cast<float>(x);
    ASSERT_EQ(bits(leon2___powisf2(xf, n)), bits(__builtin_powif(xf, n))) << xf << "^" << n;
  }
  EXPECT_EQ(leon2___powidf2(3.0, 0), 1.0);
  EXPECT_EQ(leon2___powidf2(2.0, -2), 0.25);
}

TEST(Leon2V8Helpers, BitCounting) {
  Gen g;
  for (int k = 0; k < kDraws; k++) {
    const std::uint64_t u = g.u64();
    const std::uint32_t w = static_cast<std::uint32_t>(u);
    if (w) {
      ASSERT_EQ(leon2___clzsi2(w), __builtin_clz(w));
      ASSERT_EQ(leon2___ctzsi2(w), __builtin_ctz(w));
    }
    if (u) {
      ASSERT_EQ(leon2___clzdi2(u), __builtin_clzll(u));
    }
    ASSERT_EQ(leon2___ffssi2(w), __builtin_ffs(static_cast<int>(w)));
    ASSERT_EQ(leon2___ffsdi2(u), __builtin_ffsll(static_cast<long long>(u)));
    ASSERT_EQ(leon2___popcountsi2(w), __builtin_popcount(w));
    ASSERT_EQ(leon2___popcountdi2(u), __builtin_popcountll(u));
    ASSERT_EQ(leon2___bswapsi2(w), __builtin_bswap32(w));
    ASSERT_EQ(leon2___bswapdi2(u), __builtin_bswap64(u));
  }
}

}  // namespace
