// The catalog format: bit-exact round trip, explicit big-endian layout, CRC-32 (gnc::wire::crc32) in
// the header, streaming.
#include <gtest/gtest.h>

#include <cstring>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/wire/crc32.hpp"
#include "rocket_car_fixture.hpp"
#include "small_catalog.hpp"

using namespace gnc::feedback_law;

namespace {

std::uint64_t bits(double d) {
  std::uint64_t v;
  std::memcpy(&v, &d, 8);
  return v;
}

void expect_same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (Eigen::Index i = 0; i < a.size(); ++i) ASSERT_EQ(bits(a.data()[i]), bits(b.data()[i])) << i;
}

void expect_same(const Catalog& a, const Catalog& b) {
  EXPECT_EQ(a.problem, b.problem);
  EXPECT_EQ(a.metadata, b.metadata);
  EXPECT_EQ(a.layout.tau, b.layout.tau);
  EXPECT_EQ(a.layout.nodes, b.layout.nodes);
  EXPECT_EQ(a.layout.free_duration, b.layout.free_duration);
  EXPECT_EQ(a.np, b.np);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.dense_tau, b.dense_tau);
  expect_same_bits(a.dense_p, b.dense_p);
  EXPECT_EQ(a.nominal_tau, b.nominal_tau);
  expect_same_bits(a.nominal_u, b.nominal_u);
  expect_same_bits(a.nominal_x, b.nominal_x);
  ASSERT_EQ(a.lp(), b.lp());
  for (int i = 0; i < a.lp(); ++i) {
    const auto& x = a.references[i].data;
    const auto& y = b.references[i].data;
    EXPECT_EQ(a.references[i].tau, b.references[i].tau);
    EXPECT_EQ(a.references[i].time, b.references[i].time);
    expect_same_bits(x.z0, y.z0);
    expect_same_bits(x.p0, y.p0);
    expect_same_bits(x.z_offset, y.z_offset);
    expect_same_bits(x.dzdp, y.dzdp);
    expect_same_bits(x.dzdq, y.dzdq);
    expect_same_bits(x.mu0, y.mu0);
    expect_same_bits(x.dmudp, y.dmudp);
    expect_same_bits(x.dmudq, y.dmudq);
    expect_same_bits(x.z_lower, y.z_lower);
    expect_same_bits(x.z_upper, y.z_upper);
    EXPECT_EQ(x.active_constraints, y.active_constraints);
    ASSERT_EQ(x.active_bounds.size(), y.active_bounds.size());
    for (size_t k = 0; k < x.active_bounds.size(); ++k) {
      EXPECT_EQ(x.active_bounds[k].variable, y.active_bounds[k].variable);
      EXPECT_EQ(x.active_bounds[k].upper, y.active_bounds[k].upper);
      EXPECT_EQ(bits(x.active_bounds[k].bound), bits(y.active_bounds[k].bound));
    }
    ASSERT_EQ(x.activations.size(), y.activations.size());
    for (size_t k = 0; k < x.activations.size(); ++k) {
      EXPECT_EQ(x.activations[k].bound.variable, y.activations[k].bound.variable);
      EXPECT_EQ(x.activations[k].bound.upper, y.activations[k].bound.upper);
      EXPECT_EQ(bits(x.activations[k].bound.bound), bits(y.activations[k].bound.bound));
      expect_same_bits(x.activations[k].direction, y.activations[k].direction);
    }
    EXPECT_EQ(x.n_eq, y.n_eq);
    EXPECT_EQ(x.n_controls, y.n_controls);
    EXPECT_EQ(x.nx, y.nx);
    EXPECT_EQ(x.defects_per_state, y.defects_per_state);
  }
}

struct Chunks {  // hands out the bytes in pieces of `step`
  const std::vector<std::uint8_t>* bytes;
  size_t pos, step;
};

size_t read_chunks(void* ctx, std::uint8_t* buf, size_t n) {
  Chunks& c = *static_cast<Chunks*>(ctx);
  size_t k = std::min({n, c.step, c.bytes->size() - c.pos});
  std::memcpy(buf, c.bytes->data() + c.pos, k);
  c.pos += k;
  return k;
}

}  // namespace

TEST(CatalogFormat, RoundTripIsBitExactWithAndWithoutMultipliers) {
  for (bool multipliers : {true, false}) {
    const Catalog c = test::small_catalog(multipliers);
    ASSERT_EQ(validate(c), "");
    const std::vector<std::uint8_t> bytes = encode(c);
    Catalog d;
    const DecodeResult r = decode(bytes.data(), bytes.size(), d);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(d.version, kCatalogVersion);
    EXPECT_EQ(d.with_multipliers(), multipliers);
    expect_same(c, d);
    EXPECT_EQ(encode(d), bytes);
  }
}

TEST(CatalogFormat, RocketCarCatalogRoundTripsBitExactly) {
  const Catalog& c = test::rocket_car();
  const std::vector<std::uint8_t> bytes = encode(c);
  Catalog d;
  const DecodeResult r = decode(bytes.data(), bytes.size(), d);
  ASSERT_TRUE(r.ok()) << r.message;
  expect_same(c, d);
  EXPECT_EQ(encode(d), bytes);
}

TEST(CatalogFormat, HeaderAndNumbersAreBigEndian) {
  const Catalog c = test::small_catalog();
  const std::vector<std::uint8_t> b = encode(c);
  ASSERT_GE(b.size(), 40u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "GNCS");
  EXPECT_EQ(b[4], 0);
  EXPECT_EQ(b[5], kCatalogVersion);
  EXPECT_EQ(b[7], 1);  // flags: multipliers
  std::uint64_t payload = 0;
  for (int i = 8; i < 16; ++i) payload = (payload << 8) | b[i];
  EXPECT_EQ(payload, b.size() - 20);
  std::uint32_t crc = 0;
  for (int i = 16; i < 20; ++i) crc = (crc << 8) | b[i];
  EXPECT_EQ(crc, gnc::wire::crc32(b.data() + 20, b.size() - 20));
  // payload starts with the problem string: length 10 as u32 big endian, then the text
  EXPECT_EQ(b[20], 0);
  EXPECT_EQ(b[23], 10);
  EXPECT_EQ(std::string(b.begin() + 24, b.begin() + 34), "test/small");
  // nominal_duration = 100.0 = 0x4059000000000000 appears in big-endian byte order
  const std::uint8_t hundred[8] = {0x40, 0x59, 0, 0, 0, 0, 0, 0};
  EXPECT_NE(std::search(b.begin(), b.end(), hundred, hundred + 8), b.end());
}

TEST(CatalogFormat, StreamingDecoderMatchesInAnyChunking) {
  const Catalog c = test::small_catalog();
  const std::vector<std::uint8_t> bytes = encode(c);
  for (size_t step : {size_t(1), size_t(7), size_t(4096), size_t(1) << 20}) {
    Chunks ch{&bytes, 0, step};
    Catalog d;
    const DecodeResult r = decode_stream(&read_chunks, &ch, d);
    ASSERT_TRUE(r.ok()) << step << ": " << r.message;
    expect_same(c, d);
  }
}
