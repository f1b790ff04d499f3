// Strict number text, shortest round-trip formatting and "did you mean".
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "scalar_text.hpp"
#include "suggest.hpp"

namespace gnc::scenario::detail {
namespace {

TEST(ScalarText, DecimalSyntax) {
  EXPECT_EQ(parse_decimal("-14.5"), -14.5);
  EXPECT_EQ(parse_decimal("+3"), 3.0);
  EXPECT_EQ(parse_decimal("1e-6"), 1e-6);
  EXPECT_EQ(parse_decimal("1.0E+3"), 1000.0);
  EXPECT_EQ(parse_decimal(".5"), 0.5);
  EXPECT_EQ(parse_decimal("5."), 5.0);
  for (const char* bad : {"", "-", ".", "e5", "1e", "1e+", "0x10", "1_000", "1,5", " 1", "1 ", "nan", "inf", "1e999"})
    EXPECT_FALSE(parse_decimal(bad).has_value()) << bad;
}

TEST(ScalarText, NonFiniteSpellings) {
  for (const char* t : {".nan", ".NaN", "nan", ".inf", "-.inf", "+.Inf", "inf", "Infinity"})
    EXPECT_TRUE(is_nonfinite_text(t)) << t;
  for (const char* t : {"1", "info", "n"}) EXPECT_FALSE(is_nonfinite_text(t)) << t;
}

TEST(ScalarText, Unsigned) {
  EXPECT_EQ(parse_unsigned("0"), 0u);
  EXPECT_EQ(parse_unsigned("18446744073709551615"), UINT64_MAX);
  for (const char* bad : {"", "-1", "+1", "1.0", "18446744073709551616", "1e3"})
    EXPECT_FALSE(parse_unsigned(bad).has_value()) << bad;
}

TEST(ScalarText, FormatReadsBackExactly) {
  EXPECT_EQ(format_number(120000.0), "120000");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-14.5), "-14.5");
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    std::optional<double> back = parse_decimal(format_number(v));
    ASSERT_TRUE(back.has_value()) << format_number(v);
    EXPECT_EQ(*back, v) << format_number(v);
  }
}

TEST(Suggest, ClosestKeyOrNothing) {
  std::vector<std::string> keys{"mass_kg", "reference_area_m2", "nose_radius_m"};
  EXPECT_EQ(closest_match("mas_kg", keys), "mass_kg");
  EXPECT_EQ(closest_match("Mass_KG", keys), "mass_kg");
  EXPECT_EQ(closest_match("refrence_area", keys), "reference_area_m2");
  EXPECT_EQ(closest_match("colour", keys), "");
  EXPECT_EQ(did_you_mean("nose_radius", keys), " (did you mean 'nose_radius_m'?)");
  EXPECT_EQ(did_you_mean("zz", {"ab"}), "");
}

}  // namespace
}  // namespace gnc::scenario::detail
