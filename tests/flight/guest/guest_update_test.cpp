// The guest's online-update frames (host build of libs/flight/guest): the update set-up is
// refused before the tracker set-up and when malformed; a catalog streamed in CatalogChunk
// frames is decoded through them (a catalog of another problem is named, a damaged one is
// refused with the decoder's message) and the frames after it are still answered; update
// requests before the set-up and DropReference of an unknown seq change nothing.
// The positive path (the entry catalog, Theta, the references) is tested against the native
// trajectory-update node in tests/leon2 (bridge_update_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

#include "../feedback_law/small_catalog.hpp"
#include "guest_test_support.hpp"

using namespace gnc;
using wire::MsgType;
using wire_test::feed;
using wire_test::nominal_tracker_setup;

namespace {

wire::UpdateSetup update_setup(std::uint32_t catalog_bytes) {
  wire::UpdateSetup u;
  u.target_velocity_mps = 430.0;
  u.target_altitude_m = 1e4;
  u.nominal_mass_kg = 1050.0;
  u.period_ticks = 100;
  u.latency_ticks = 1;
  u.catalog_bytes = catalog_bytes;
  u.p0.assign(12, 0.0);
  return u;
}

// The UpdateSetup frame followed by the catalog file in chunks of `chunk` bytes.
std::vector<std::uint8_t> setup_and_chunks(const std::vector<std::uint8_t>& file, std::size_t chunk) {
  std::vector<std::uint8_t> b = wire::frame_of(MsgType::UpdateSetup, update_setup(static_cast<std::uint32_t>(file.size())));
  for (std::size_t at = 0; at < file.size(); at += chunk) {
    const std::vector<std::uint8_t> part(file.begin() + static_cast<std::ptrdiff_t>(at),
                                         file.begin() + static_cast<std::ptrdiff_t>(std::min(file.size(), at + chunk)));
    const auto f = wire::encode_frame(static_cast<std::uint8_t>(MsgType::CatalogChunk), part);
    b.insert(b.end(), f.begin(), f.end());
  }
  return b;
}

wire::UpdateAck ack_of(const std::vector<wire::Frame>& r) {
  wire::UpdateAck a;
  EXPECT_FALSE(r.empty());
  if (r.empty()) return a;
  EXPECT_EQ(r[0].type, static_cast<std::uint8_t>(MsgType::UpdateAck));
  EXPECT_TRUE(wire::decode(r[0].payload, a));
  return a;
}

std::vector<std::uint8_t> step_frame(std::uint32_t k) {
  wire::StepRequest q;
  q.tick = k;
  q.nav.tick = k;
  q.nav.altitude_m = 40000.0;
  q.nav.velocity_mps = 4000.0;
  q.nav.energy_jkg = 5e6;
  return wire::frame_of(MsgType::StepRequest, q);
}

}  // namespace

TEST(GuestUpdate, RefusedBeforeTheTrackerAndWhenMalformed) {
  guest::GuestTracker g;
  EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::UpdateSetup, update_setup(0)))).status,
            wire::UpdateStatus::NoTracker);
  ASSERT_FALSE(feed(g, wire::frame_of(MsgType::Setup, nominal_tracker_setup())).empty());
  EXPECT_EQ(ack_of(feed(g, wire::encode_frame(static_cast<std::uint8_t>(MsgType::UpdateSetup), {1, 2}))).status,
            wire::UpdateStatus::Malformed);
  wire::UpdateSetup no_period = update_setup(0);
  no_period.period_ticks = 0;
  EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::UpdateSetup, no_period))).status, wire::UpdateStatus::BadSetup);
  // An update request before a successful update set-up is a Fault, not a reference.
  const auto r = feed(g, wire::frame_of(MsgType::UpdateRequest, wire::UpdateRequest{100, {}}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].type, static_cast<std::uint8_t>(MsgType::Fault));
  EXPECT_EQ(g.counts().malformed, 1u);
}

// The predictor-corrector's set-up: refused before the tracker, malformed, as a fallback before
// the online update's set-up, and with a zero period or step; an accepted Planner answers its
// UpdateAck and the first plan (seq 1, valid from tick 0).
TEST(GuestUpdate, PredictorSetupRefusalsAndThePlannersFirstPlan) {
  wire::PredictorSetup p;
  p.period_ticks = 100;
  p.latency_ticks = 1;
  p.step_s = 1.0;
  p.ratio_height_m = 5000.0;
  p.max_iterations = 2;
  p.tolerance_km = 0.05;
  p.altitude_weight = 1.0;
  p.factor_gain = 0.1;
  p.stop_energy_jkg = 2.2e5;
  p.max_time_s = 2000.0;
  p.altitude_floor_m = 5000.0;
  p.target_altitude_m = 1e4;
  p.target_longitude_rad = 11.3 * M_PI / 180;
  p.target_latitude_rad = 23.3 * M_PI / 180;
  p.entry_latitude_rad = 25.0 * M_PI / 180;
  p.nominal_altitude_m = 1.2e5;
  p.nominal_latitude_rad = 25.0 * M_PI / 180;
  p.nominal_velocity_mps = 5440.8;
  p.nominal_flight_path_rad = -14.5 * M_PI / 180;
  p.nominal_heading_rad = 97.4 * M_PI / 180;
  guest::GuestTracker g;
  EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::PredictorSetup, p))).status, wire::UpdateStatus::NoTracker);
  ASSERT_FALSE(feed(g, wire::frame_of(MsgType::Setup, nominal_tracker_setup())).empty());
  EXPECT_EQ(ack_of(feed(g, wire::encode_frame(static_cast<std::uint8_t>(MsgType::PredictorSetup), {0, 1}))).status,
            wire::UpdateStatus::Malformed);
  wire::PredictorSetup fallback = p;
  fallback.role = wire::PredictorRole::Fallback;
  EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::PredictorSetup, fallback))).status, wire::UpdateStatus::BadSetup);
  for (double wire::PredictorSetup::*bad : {&wire::PredictorSetup::step_s, &wire::PredictorSetup::ratio_height_m}) {
    wire::PredictorSetup b = p;
    b.*bad = 0.0;
    EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::PredictorSetup, b))).status, wire::UpdateStatus::BadSetup);
  }
  wire::PredictorSetup no_period = p;
  no_period.period_ticks = 0;
  EXPECT_EQ(ack_of(feed(g, wire::frame_of(MsgType::PredictorSetup, no_period))).status, wire::UpdateStatus::BadSetup);
  const auto r = feed(g, wire::frame_of(MsgType::PredictorSetup, p));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(ack_of(r).status, wire::UpdateStatus::Ok);
  wire::UpdateReply first;
  ASSERT_EQ(r[1].type, static_cast<std::uint8_t>(MsgType::UpdateReply));
  ASSERT_TRUE(wire::decode(r[1].payload, first));
  EXPECT_EQ(first.reference.seq, 1u);
  EXPECT_EQ(first.reference.valid_from_tick, 0u);
  EXPECT_NE(first.reference.reason.find("predictor-corrector"), std::string::npos) << first.reference.reason;
  EXPECT_EQ(g.counts().malformed, 1u);
}

TEST(GuestUpdate, CatalogStreamedInChunksIsDecodedAndChecked) {
  const std::vector<std::uint8_t> file = feedback_law::encode(feedback_law::test::small_catalog());
  for (std::size_t chunk : {std::size_t{7}, std::size_t{1000}, file.size()}) {
    guest::GuestTracker g;
    ASSERT_FALSE(feed(g, wire::frame_of(MsgType::Setup, nominal_tracker_setup())).empty());
    // The small catalog decodes (every chunk consumed) but is not one of the entry problem.
    std::vector<std::uint8_t> bytes = setup_and_chunks(file, chunk);
    const auto step = step_frame(0);
    bytes.insert(bytes.end(), step.begin(), step.end());
    const auto r = feed(g, bytes);
    const wire::UpdateAck a = ack_of(r);
    EXPECT_EQ(a.status, wire::UpdateStatus::WrongProblem) << a.text;
    EXPECT_NE(a.text.find("12 parameters"), std::string::npos) << a.text;
    // The step request after the catalog is answered: the chunks were taken, nothing more.
    ASSERT_EQ(r.size(), 2u) << chunk;
    EXPECT_EQ(r[1].type, static_cast<std::uint8_t>(MsgType::StepReply));
    EXPECT_EQ(g.counts().malformed, 0u);
  }
}

TEST(GuestUpdate, DamagedOrShortCatalogIsRefusedWithTheDecodersMessage) {
  std::vector<std::uint8_t> file = feedback_law::encode(feedback_law::test::small_catalog());
  file[file.size() / 2] ^= 0x10;  // inside the payload: the catalog's own CRC no longer matches
  guest::GuestTracker g;
  ASSERT_FALSE(feed(g, wire::frame_of(MsgType::Setup, nominal_tracker_setup())).empty());
  wire::UpdateAck a = ack_of(feed(g, setup_and_chunks(file, 500)));
  EXPECT_EQ(a.status, wire::UpdateStatus::BadCatalog);
  EXPECT_FALSE(a.text.empty());
  // The link ends inside the catalog (no read_link): refused, not waited for.
  file = feedback_law::encode(feedback_law::test::small_catalog());
  std::vector<std::uint8_t> bytes = setup_and_chunks(file, 500);
  bytes.resize(bytes.size() - 600);
  a = ack_of(feed(g, bytes));
  EXPECT_EQ(a.status, wire::UpdateStatus::BadCatalog);
}
