// CDR serialisation for recording, type names and embedded IDL text.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gnc/dds/topic_types.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

TEST(DdsCdr, TickBytesFollowTheCdrRules) {
  // Hand-made reference (OMG CDR, little endian): encapsulation 00 01 00 00; uint32 tick;
  // 4 bytes padding to align the double; double time_s; uint32 refs_published; bool final.
  const std::vector<std::uint8_t> b = serialize(msg::Tick{0x01020304u, 1.5, 7u, true});
  const std::vector<std::uint8_t> want = {0x00, 0x01, 0x00, 0x00,                          //
                                          0x04, 0x03, 0x02, 0x01, 0x00, 0x00, 0x00, 0x00,  //
                                          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf8, 0x3f,  //
                                          0x07, 0x00, 0x00, 0x00, 0x01};
  EXPECT_EQ(b, want);
}

TEST(DdsCdr, ReferenceTrajectorySizeMatchesTheLayout) {
  msg::ReferenceTrajectory r;
  r.reason = "ok";  // length 3 with the terminating NUL
  r.energy_jkg.assign(100, 1.0);
  // header 4 | seq, computed, valid_from 12 | valid 1 + pad 3 | source 4 | reason 4+3 + pad 1
  // | iterations 4 | energy: length 4 + pad 4 (doubles align to 8) + 800 | ten empty
  // sequences: 10 * 4
  EXPECT_EQ(serialize(r).size(), 4u + 12 + 4 + 4 + 8 + 4 + 808 + 40);
}

TEST(DdsCdr, EveryTopicRoundTrips) {
  for (const msg::Message& m : test::make_samples(3)) {
    const std::vector<std::uint8_t> b = serialize(m);
    ASSERT_GE(b.size(), 4u);
    EXPECT_EQ(b[0], 0x00);
    EXPECT_EQ(b[1], 0x01);  // CDR little endian
    EXPECT_TRUE(test::equal(deserialize(msg::topic_of(m), b), m))
        << msg::topic_name(msg::topic_of(m));
  }
}

TEST(DdsCdr, TruncatedBytesAreRejected) {
  const auto samples = test::make_samples(3);
  const std::vector<std::uint8_t> b = serialize(samples[4]);  // a ReferenceTrajectory
  EXPECT_THROW(deserialize(msg::Topic::ReferenceTrajectory, b.data(), b.size() / 2),
               std::invalid_argument);
  EXPECT_THROW(deserialize(msg::Topic::Tick, b.data(), 2), std::invalid_argument);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DdsCdr, TypeNamesAndIdlTexts) {
  const char* files[] = {
      "Tick",        "TruthState", "ImuSample", "NavEstimate", "ReferenceTrajectory",
      "BankCommand", "NodeStatus", "RunResult"};
  for (int i = 0; i < msg::kTopicCount; ++i) {
    const auto t = static_cast<msg::Topic>(i);
    EXPECT_EQ(std::string(type_name(t)), std::string("gnc::idl::") + files[i]);
    const std::string text = read_file(std::string(GNC_IDL_DIR) + "/" + files[i] + ".idl");
    ASSERT_FALSE(text.empty()) << files[i];
    EXPECT_EQ(std::string(idl_text(t)), text);
    EXPECT_NE(text.find(std::string("struct ") + files[i] + " {"), std::string::npos);
  }
}

}  // namespace
}  // namespace gnc::dds
