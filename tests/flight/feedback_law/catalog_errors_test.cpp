// A truncated, corrupted, foreign, wrong-version or inconsistent catalog is refused with a
// message that says why; the host file helpers name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "byte_order_for_tests.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/wire/crc32.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "small_catalog.hpp"

using namespace gnc::feedback_law;

namespace {

DecodeResult decode_bytes(const std::vector<std::uint8_t>& b, Catalog& out) { return decode(b.data(), b.size(), out); }

void reseal(std::vector<std::uint8_t>& b) {  // recompute the CRC after a deliberate edit
  test::put_u32(b.data() + 16, gnc::wire::crc32(b.data() + 20, b.size() - 20));
}

}  // namespace

TEST(CatalogErrors, TruncatedAnywhereIsRefused) {
  const std::vector<std::uint8_t> bytes = encode(test::small_catalog());
  for (size_t keep : {size_t(0), size_t(3), size_t(19), size_t(20), size_t(21), bytes.size() / 2, bytes.size() - 1}) {
    Catalog c;
    c.problem = "stale";
    const DecodeResult r = decode(bytes.data(), keep, c);
    EXPECT_EQ(r.status, DecodeStatus::Truncated) << keep << ": " << r.message;
    EXPECT_NE(r.message.find("truncated"), std::string::npos) << r.message;
    EXPECT_TRUE(c.problem.empty());  // left empty
  }
  Catalog c;
  EXPECT_NE(decode(bytes.data(), bytes.size() / 2, c).message.find("data ends after"), std::string::npos);
}

TEST(CatalogErrors, AnyFlippedPayloadByteIsACorruption) {
  const std::vector<std::uint8_t> bytes = encode(test::small_catalog());
  for (size_t at = 20; at < bytes.size(); at += 37) {
    std::vector<std::uint8_t> b = bytes;
    b[at] ^= 0x10;
    Catalog c;
    const DecodeResult r = decode_bytes(b, c);
    EXPECT_EQ(r.status, DecodeStatus::BadChecksum) << at << ": " << r.message;
    EXPECT_NE(r.message.find("CRC-32"), std::string::npos);
  }
}

TEST(CatalogErrors, WrongMagicVersionAndFlags) {
  const std::vector<std::uint8_t> bytes = encode(test::small_catalog());
  Catalog c;
  std::vector<std::uint8_t> b = bytes;
  b[0] = 'X';
  EXPECT_EQ(decode_bytes(b, c).status, DecodeStatus::BadMagic);
  b = bytes;
  b[5] = kCatalogVersion + 1;
  DecodeResult r = decode_bytes(b, c);
  EXPECT_EQ(r.status, DecodeStatus::BadVersion);
  EXPECT_NE(r.message.find("format version 3, this build reads version 2"), std::string::npos) << r.message;
  b = bytes;
  b[6] = 0x80;
  EXPECT_EQ(decode_bytes(b, c).status, DecodeStatus::InconsistentSizes);
}

TEST(CatalogErrors, TrailingBytesAreRefused) {
  std::vector<std::uint8_t> b = encode(test::small_catalog());
  b.push_back(0);
  Catalog c;
  EXPECT_EQ(decode_bytes(b, c).status, DecodeStatus::TrailingBytes);
}

TEST(CatalogErrors, InconsistentSizesNameTheField) {
  Catalog bad = test::small_catalog();
  bad.references[1].data.dzdp.resize(bad.nz(), 2);  // np = 3
  EXPECT_NE(validate(bad).find("references[1].dzdp"), std::string::npos) << validate(bad);
  Catalog c;
  DecodeResult r = decode_bytes(encode(bad), c);
  EXPECT_EQ(r.status, DecodeStatus::InconsistentSizes);
  EXPECT_NE(r.message.find("references[1].dzdp"), std::string::npos) << r.message;

  bad = test::small_catalog();
  bad.references[1].tau = 0.15;  // not a point of T_dense
  EXPECT_NE(validate(bad).find("references[1].tau"), std::string::npos) << validate(bad);
  bad = test::small_catalog();
  bad.dense_p(1, 2) += 1e-15;  // p0(tau) must hold the reference parameters exactly
  EXPECT_NE(validate(bad).find("dense_p(1, 2)"), std::string::npos) << validate(bad);

  // A count that runs past the payload (sealed with a valid CRC) names the field.
  std::vector<std::uint8_t> b = encode(test::small_catalog());
  test::put_u32(b.data() + 20, 0x7FFFFFFFu);  // length of the problem string
  reseal(b);
  r = decode_bytes(b, c);
  EXPECT_EQ(r.status, DecodeStatus::InconsistentSizes);
  EXPECT_NE(r.message.find("field 'problem' at byte 24"), std::string::npos) << r.message;
}

// Counts forged past a payload that the header claims but the data does not hold: decoding
// neither allocates what they ask for (a terabyte of references, a 2^31 x 2^30 matrix whose byte
// count wraps around 2^64) nor throws; the data simply ends (found by the catalog fuzz harness).
TEST(CatalogErrors, ForgedCountsBeyondTheDataAllocateNothingAndThrowNothing) {
  Catalog c = test::small_catalog();
  c.references.clear();
  c.nominal_tau.clear();
  c.nominal_u.resize(0, 0);
  c.nominal_x.resize(0, 0);
  std::vector<std::uint8_t> b = encode(c);
  const std::size_t references_at = b.size() - 24;  // count, then nominal_tau's count and 2 x 2 matrix sizes
  test::put_u32(b.data() + 8, 0x40000000u);       // payload size 2^62
  test::put_u32(b.data() + references_at, 0xFFFFFFFFu);
  Catalog out;
  DecodeResult r;
  EXPECT_NO_THROW(r = decode_bytes(b, out));
  EXPECT_EQ(r.status, DecodeStatus::Truncated) << r.message;

  b.resize(references_at);  // a dense_p of 2^31 x 2^30 instead
  const std::size_t dense_p_at = b.size() - 8 - 8 * static_cast<std::size_t>(c.dense_p.size());
  test::put_u32(b.data() + dense_p_at, 0x80000000u);
  test::put_u32(b.data() + dense_p_at + 4, 0x40000000u);
  EXPECT_NO_THROW(r = decode_bytes(b, out));
  EXPECT_EQ(r.status, DecodeStatus::Truncated) << r.message;
}

// The CRC only says the bytes are those written: a catalog written with a NaN or an infinity
// passes it and is refused by the number check, naming the field and its index.
TEST(CatalogErrors, NonFiniteNumbersBehindARightCrcNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Catalog bad = test::small_catalog();
  bad.references[1].data.dzdp(2, 1) = nan;
  Catalog c;
  DecodeResult r = decode_bytes(encode(bad), c);
  EXPECT_EQ(r.status, DecodeStatus::BadNumber) << r.message;
  EXPECT_EQ(r.message, "catalog with a number that is not finite: references[1].dzdp(2, 1): not a finite number");
  bad = test::small_catalog();
  bad.references[0].data.z0[1] = inf;
  EXPECT_EQ(validate(bad), "references[0].z0[1]: not a finite number");
  bad = test::small_catalog();
  bad.dense_p(0, 1) = nan;
  EXPECT_EQ(check_numbers(bad), "dense_p(0, 1): not a finite number");
  bad = test::small_catalog();
  bad.references[0].data.z_upper[0] = inf;  // an unbounded variable is fine
  EXPECT_EQ(check_numbers(bad), "");
  bad.references[0].data.z_lower[0] = nan;
  EXPECT_NE(check_numbers(bad).find("references[0].z_lower[0]"), std::string::npos) << check_numbers(bad);
  bad = test::small_catalog();
  bad.nominal_duration = inf;
  EXPECT_EQ(check_numbers(bad), "nominal_duration: not a finite number");
}

TEST(CatalogErrors, BadBoundActivationsNameTheField) {
  Catalog bad = test::small_catalog();
  bad.references[1].data.activations[0].direction[4] = 0.5;  // must be +1 for an upper bound
  EXPECT_NE(validate(bad).find("references[1].activations[0].direction"), std::string::npos) << validate(bad);
  bad = test::small_catalog();
  bad.references[0].data.activations[0].direction.resize(3);
  EXPECT_NE(validate(bad).find("references[0].activations[0].direction: 3 entries"), std::string::npos) << validate(bad);
  bad = test::small_catalog();
  bad.references[0].data.activations[0].bound = {1, true, 0.5};  // bound 1 is active already
  bad.references[0].data.activations[0].direction[1] = 1.0;
  EXPECT_NE(validate(bad).find("references[0].activations[0]: the bound is active already"), std::string::npos)
      << validate(bad);
  bad = test::small_catalog();
  bad.references[0].data.activations[0].bound.bound = 9.0;
  EXPECT_NE(validate(bad).find("references[0].activations[0].bound"), std::string::npos) << validate(bad);
}

TEST(CatalogErrors, FileHelpersNameTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gnc_feedback_law_catalog_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "small.gncs";
  const Catalog c = test::small_catalog();
  write_catalog_file(file, c);
  const Catalog d = read_catalog_file(file);
  EXPECT_EQ(encode(d), encode(c));
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x5a');
  }
  try {
    read_catalog_file(file);
    FAIL() << "corrupted file accepted";
  } catch (const CatalogError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC-32"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_catalog_file(dir / "missing.gncs"), CatalogError);
  Catalog bad = c;
  bad.weights.pop_back();
  EXPECT_THROW(write_catalog_file(dir / "bad.gncs", bad), CatalogError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.gncs"));
  std::filesystem::remove_all(dir);
}
