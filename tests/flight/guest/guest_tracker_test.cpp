// The guest's frame handling (host build of libs/flight/guest): refusals before and during
// set-up, malformed payloads counted, and the reference choice of the drag-tracking node
// (announced seq only, valid_from_tick) giving the same commands as a DragTracker driven directly.
#include <gtest/gtest.h>

#include <cmath>

#include "guest_test_support.hpp"

using namespace gnc;
using wire::MsgType;
using wire_test::feed;
using wire_test::frames_of;
using wire_test::nominal_tracker_setup;

namespace {

// A reference of constant drag level `drag` (spline derivatives: no states).
msg::ReferenceTrajectory reference(std::uint32_t seq, double drag, std::uint32_t valid_from) {
  msg::ReferenceTrajectory r;
  r.seq = seq;
  r.valid = true;
  r.valid_from_tick = valid_from;
  for (int i = 0; i < 10; ++i) {
    r.energy_jkg.push_back(1.5e7 - i * 1.4e6);
    r.drag_mps2.push_back(drag + i);
    r.lod_vertical.push_back(0.1);
  }
  return r;
}

msg::NavEstimate nav(std::uint32_t tick) {
  msg::NavEstimate n;
  n.tick = tick;
  n.altitude_m = 40000.0;
  n.velocity_mps = 4000.0;
  n.flight_path_rad = -0.1;
  n.heading_rad = 1.7;
  n.latitude_rad = 0.4;
  n.energy_jkg = 0.5 * 4000.0 * 4000.0 - 3.0e6;
  n.drag_mps2 = 30.0;
  n.lift_mps2 = 6.0;
  return n;
}

}  // namespace

TEST(GuestTracker, RefusesStepsBeforeSetupAndBadTables) {
  guest::GuestTracker g;
  auto r = feed(g, wire::frame_of(MsgType::StepRequest, wire::StepRequest{0, 0.0, 0, nav(0)}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].type, static_cast<std::uint8_t>(MsgType::Fault));
  wire::TrackerSetup bad = nominal_tracker_setup();
  bad.density_kgm3[3] = -1.0;
  r = feed(g, wire::frame_of(MsgType::Setup, bad));
  wire::SetupAck ack;
  ASSERT_TRUE(wire::decode(r.at(0).payload, ack));
  EXPECT_EQ(ack.status, wire::SetupStatus::BadAtmosphere);
  r = feed(g, wire::encode_frame(static_cast<std::uint8_t>(MsgType::Setup), {1, 2, 3}));
  ASSERT_TRUE(wire::decode(r.at(0).payload, ack));
  EXPECT_EQ(ack.status, wire::SetupStatus::Malformed);
  EXPECT_EQ(g.counts().malformed, 1u);
}

TEST(GuestTracker, ChoosesReferencesAsTheNodeDoes) {
  guest::GuestTracker g;
  const wire::TrackerSetup s = nominal_tracker_setup();
  auto r = feed(g, wire::frame_of(MsgType::Setup, s));
  wire::SetupAck ack;
  ASSERT_TRUE(wire::decode(r.at(0).payload, ack));
  ASSERT_EQ(ack.status, wire::SetupStatus::Ok);
  guidance::GuidanceModel model{s.planet, s.vehicle, {}, {}};
  ASSERT_TRUE(model.atmosphere.fit(s.altitude_m, s.density_kgm3, s.sound_speed_mps));
  ASSERT_TRUE(model.aero.fit(s.mach, s.cd, s.cl));
  guidance::DragTracker direct(s.config, model);

  feed(g, wire::frame_of(MsgType::Reference, reference(1, 20.0, 0)));
  feed(g, wire::frame_of(MsgType::Reference, reference(2, 40.0, 3)));  // valid from tick 3
  for (std::uint32_t k = 0; k < 6; ++k) {
    const std::uint32_t announced = k < 2 ? 1 : 2;  // seq 2 announced from tick 2, valid from 3
    if (k == 0) direct.set_reference(reference(1, 20.0, 0));
    if (k == 3) direct.set_reference(reference(2, 40.0, 3));
    const msg::BankCommand want = direct.step(nav(k));
    r = feed(g, wire::frame_of(MsgType::StepRequest, wire::StepRequest{k, 0.1 * k, announced, nav(k)}));
    wire::StepReply reply;
    ASSERT_TRUE(wire::decode(r.at(0).payload, reply));
    EXPECT_EQ(reply.command.tick, k);
    EXPECT_EQ(reply.command.bank_cmd_rad, want.bank_cmd_rad) << k;
    EXPECT_EQ(reply.command.drag_ref_mps2, want.drag_ref_mps2) << k;
    EXPECT_EQ(reply.command.ref_seq, k < 3 ? 1u : 2u) << k;
  }
  // A malformed step request is counted and not answered.
  r = feed(g, wire::encode_frame(static_cast<std::uint8_t>(MsgType::StepRequest), {0}));
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(g.counts().malformed, 1u);
}
