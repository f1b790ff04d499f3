// Guest messages: every field survives a round trip; a payload one byte short or long, or a
// vector count that overruns, is refused; a hand-checked StepRequest prefix.
#include <gtest/gtest.h>

#include "wire_test_support.hpp"

using namespace gnc;
using namespace gnc::wire;

namespace {
using wire_test::expect_size_checked;

msg::ReferenceTrajectory sample_reference() {
  msg::ReferenceTrajectory r;
  r.seq = 3;
  r.computed_tick = 100;
  r.valid_from_tick = 101;
  r.valid = true;
  r.iterations = 7;
  for (int i = 0; i < 5; ++i) {
    r.energy_jkg.push_back(1e7 - i * 1e6);
    r.drag_mps2.push_back(1.0 + i);
    r.lod_vertical.push_back(0.1 * i);
    r.altitude_m.push_back(1e5 - i * 1e4);
    r.velocity_mps.push_back(5000.0 - i);
    r.flight_path_rad.push_back(-0.2 + 0.01 * i);
  }
  return r;
}
}  // namespace

// The set-up carries every field of the tracker configuration: 17 doubles and two bools. A new
// field changes the size; then add it to setup_fields (libs/flight/wire/src/guest_messages.cpp) and here.
TEST(GuestMessages, SetupCoversTheWholeTrackerConfig) {
  EXPECT_EQ(sizeof(guidance::DragTrackerConfig), 19u * sizeof(double))
      << "DragTrackerConfig changed: update setup_fields in libs/flight/wire/src/guest_messages.cpp";
  EXPECT_EQ(sizeof(models::Planet), 5u * sizeof(double));
  EXPECT_EQ(sizeof(models::Vehicle), 4u * sizeof(double));
}

TEST(GuestMessages, SetupRoundTrip) {
  TrackerSetup s;
  s.config.blend.start_fraction = 0.25;
  s.config.omega_per_jkg = 3e-6;
  s.config.law_uses_sensed_drag = false;
  s.config.relative_error = true;
  s.config.max_time_frequency_rad_s = 0.07;
  s.config.feedback_limit = 0.5;
  s.config.deadband.velocity_low_mps = 1234.5;
  s.planet = models::Planet::guidance();
  s.vehicle.mass = 999.0;
  s.altitude_m = {0, 1, 2, 3};
  s.density_kgm3 = {4, 3, 2, 1};
  s.sound_speed_mps = {200, 201, 202, 203};
  s.mach = {1, 2, 3, 4, 5};
  s.cd = {1.6, 1.6, 1.5, 1.5, 1.4};
  s.cl = {0.3, 0.3, 0.3, 0.3, 0.3};
  s.every_ticks = 2;
  TrackerSetup b;
  ASSERT_TRUE(decode(encode(s), b));
  EXPECT_EQ(b.config.omega_per_jkg, 3e-6);
  EXPECT_FALSE(b.config.law_uses_sensed_drag);
  EXPECT_TRUE(b.config.relative_error);
  EXPECT_EQ(b.config.max_time_frequency_rad_s, 0.07);
  EXPECT_EQ(b.config.feedback_limit, 0.5);
  EXPECT_EQ(b.config.deadband.velocity_low_mps, 1234.5);
  EXPECT_EQ(b.config.blend.start_fraction, 0.25);
  EXPECT_EQ(b.config.target_latitude_rad, s.config.target_latitude_rad);
  EXPECT_FALSE(b.planet.rotation);
  EXPECT_EQ(b.planet.mu, s.planet.mu);
  EXPECT_EQ(b.vehicle.mass, 999.0);
  EXPECT_EQ(b.density_kgm3, s.density_kgm3);
  EXPECT_EQ(b.cd, s.cd);
  EXPECT_EQ(b.every_ticks, 2u);
  expect_size_checked(s);
}

TEST(GuestMessages, ReferenceRoundTrip) {
  const msg::ReferenceTrajectory r = sample_reference();
  msg::ReferenceTrajectory b;
  ASSERT_TRUE(decode(encode(r), b));
  EXPECT_EQ(b.seq, 3u);
  EXPECT_EQ(b.valid_from_tick, 101u);
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.iterations, 7);
  EXPECT_EQ(b.energy_jkg, r.energy_jkg);
  EXPECT_EQ(b.flight_path_rad, r.flight_path_rad);
  expect_size_checked(r);
  // A count larger than the bytes present is refused, not read past the end.
  std::vector<std::uint8_t> p = encode(r);
  p[17] = 0xFF;  // high byte of the first vector count (after seq, ticks, valid, iterations)
  EXPECT_FALSE(decode(p, b));
}

TEST(GuestMessages, StepRoundTripAndLayout) {
  StepRequest q;
  q.tick = 0x01020304;
  q.time_s = 1.0;
  q.refs_published = 2;
  q.nav.tick = 0x01020304;
  q.nav.mass_factor_var = 0.5;
  const std::vector<std::uint8_t> p = encode(q);
  ASSERT_EQ(p.size(), 4u + 8 + 4 + 4 + 17 * 8);
  EXPECT_EQ(p[0], 0x01);
  EXPECT_EQ(p[3], 0x04);
  EXPECT_EQ(p[4], 0x3F);  // 1.0 = 3FF0...
  EXPECT_EQ(p[5], 0xF0);
  StepRequest b;
  ASSERT_TRUE(decode(p, b));
  EXPECT_EQ(b.nav.mass_factor_var, 0.5);
  EXPECT_EQ(b.refs_published, 2u);
  expect_size_checked(q);

  StepReply r;
  r.command.tick = 9;
  r.command.bank_cmd_rad = -1.25;
  r.command.reversals = -3;
  r.counts.bad_crc = 4;
  r.counts.heap_bytes = 123456;
  StepReply rb;
  ASSERT_TRUE(decode(encode(r), rb));
  EXPECT_EQ(rb.command.bank_cmd_rad, -1.25);
  EXPECT_EQ(rb.command.reversals, -3);
  EXPECT_EQ(rb.counts.bad_crc, 4u);
  EXPECT_EQ(rb.counts.heap_bytes, 123456u);
  expect_size_checked(r);
}

TEST(GuestMessages, SmallMessages) {
  expect_size_checked(Ready{1, 2});
  SetupAck a{SetupStatus::BadAero, 77};
  SetupAck ab;
  ASSERT_TRUE(decode(encode(a), ab));
  EXPECT_EQ(ab.status, SetupStatus::BadAero);
  EXPECT_EQ(ab.heap_bytes, 77u);
  std::vector<std::uint8_t> p = encode(a);
  p[0] = 99;  // unknown status
  EXPECT_FALSE(decode(p, ab));
  Fault f{3, "out of memory"};
  Fault fb;
  ASSERT_TRUE(decode(encode(f), fb));
  EXPECT_EQ(fb.text, "out of memory");
  EXPECT_EQ(fb.code, 3);
  const auto fr = frame_of(MsgType::Fault, f);
  EXPECT_EQ(fr[2], 0x7F);
}
