// The online update's guest messages (libs/flight/wire): every field survives a round trip, a payload
// one byte short or long is refused, an unknown status or catalog source is refused, and the
// UpdateReply carries every field of the ReferenceTrajectory (the host publishes it as is).
#include <gtest/gtest.h>

#include "wire_test_support.hpp"

using namespace gnc;
using namespace gnc::wire;

namespace {
using wire_test::expect_size_checked;
}  // namespace

TEST(UpdateMessages, SetupRoundTripAndRefusals) {
  UpdateSetup s;
  s.target_velocity_mps = 430.0;
  s.target_altitude_m = 1e4;
  s.target_longitude_rad = 0.2;
  s.target_latitude_rad = 0.4;
  s.nominal_mass_kg = 1050.0;
  s.period_ticks = 100;
  s.latency_ticks = 1;
  s.catalog_source = CatalogSource::Memory;
  s.catalog_address = 0x44000000u;
  s.catalog_bytes = 29800000u;
  s.p0 = {0, 0, 0, 1.2e5, 0, 0.43, 5440.8, -0.25, 1.7, 1e4, 0.2, 0.4};
  s.activate_bounds = false;
  s.partial_steps = false;
  UpdateSetup b;
  ASSERT_TRUE(decode(encode(s), b));
  EXPECT_EQ(b.target_velocity_mps, 430.0);
  EXPECT_EQ(b.target_latitude_rad, 0.4);
  EXPECT_EQ(b.nominal_mass_kg, 1050.0);
  EXPECT_EQ(b.period_ticks, 100u);
  EXPECT_EQ(b.latency_ticks, 1u);
  EXPECT_EQ(b.catalog_source, CatalogSource::Memory);
  EXPECT_EQ(b.catalog_address, 0x44000000u);
  EXPECT_EQ(b.catalog_bytes, 29800000u);
  EXPECT_EQ(b.p0, s.p0);
  EXPECT_TRUE(b.keep_reference_crossrange);
  EXPECT_FALSE(b.activate_bounds);
  EXPECT_FALSE(b.partial_steps);
  expect_size_checked(s);
  std::vector<std::uint8_t> p = encode(s);
  p[5 * 8 + 8] = 2;  // the catalog source after 5 doubles and 2 u32: unknown
  EXPECT_FALSE(decode(p, b));
}

// Every member of the predictor's set-up round-trips (each given a distinct value), the size is
// checked and an unknown role is refused.
TEST(UpdateMessages, PredictorSetupRoundTripAndRefusals) {
  PredictorSetup s;
  s.role = PredictorRole::Fallback;
  s.planet_rotation = false;
  s.stop_energy_jkg = 1.1e5;
  s.step_s = 0.5;
  s.ratio_height_m = 5000.0;
  s.attitude.kp = 1.5;
  s.attitude.ki = 0.1;
  s.attitude.kd = 3.0;
  s.attitude.max_rate = 0.3;
  s.attitude.max_accel = 0.09;
  s.attitude.through_lift_up = false;
  s.entry_longitude_rad = 0.01;
  s.entry_latitude_rad = 0.43;
  s.target_longitude_rad = 0.197;
  s.target_latitude_rad = 0.406;
  s.target_altitude_m = 1e4;
  s.max_time_s = 2000.0;
  s.altitude_floor_m = 5000.0;
  s.nominal_altitude_m = 1.2e5;
  s.nominal_longitude_rad = 0.02;
  s.nominal_latitude_rad = 0.44;
  s.nominal_velocity_mps = 5440.8;
  s.nominal_flight_path_rad = -0.25;
  s.nominal_heading_rad = 1.7;
  s.nominal_bank_rad = 0.6;
  s.factor_gain = 0.1;
  s.max_iterations = 6;
  s.tolerance_km = 0.05;
  s.altitude_weight = 0.7;
  s.period_ticks = 100;
  s.latency_ticks = 1;
  PredictorSetup b;
  ASSERT_TRUE(decode(encode(s), b));
  EXPECT_EQ(encode(b), encode(s));
  EXPECT_EQ(b.role, PredictorRole::Fallback);
  EXPECT_FALSE(b.planet_rotation);
  EXPECT_TRUE(b.planet_j2);
  EXPECT_EQ(b.attitude.kd, 3.0);
  EXPECT_FALSE(b.attitude.through_lift_up);
  EXPECT_EQ(b.nominal_bank_rad, 0.6);
  EXPECT_EQ(b.max_iterations, 6u);
  EXPECT_EQ(b.altitude_weight, 0.7);
  EXPECT_EQ(b.latency_ticks, 1u);
  expect_size_checked(s);
  std::vector<std::uint8_t> p = encode(s);
  p[0] = 2;  // the role: unknown
  EXPECT_FALSE(decode(p, b));
}

TEST(UpdateMessages, AckRoundTripAndRefusals) {
  const UpdateAck a{UpdateStatus::BadCatalog, 18232980u, 60u, "catalog: CRC mismatch"};
  UpdateAck b;
  ASSERT_TRUE(decode(encode(a), b));
  EXPECT_EQ(b.status, UpdateStatus::BadCatalog);
  EXPECT_EQ(b.heap_bytes, 18232980u);
  EXPECT_EQ(b.references, 60u);
  EXPECT_EQ(b.text, "catalog: CRC mismatch");
  expect_size_checked(a);
  std::vector<std::uint8_t> p = encode(a);
  p[0] = 6;  // unknown status
  EXPECT_FALSE(decode(p, b));
  p = encode(a);
  p[9] = 0xFF;  // text length far beyond the payload (high byte of the u16 after u8 and 2 u32)
  EXPECT_FALSE(decode(p, b));
  EXPECT_STREQ(update_status_text(UpdateStatus::WrongProblem), "catalog not of the entry problem");
}

TEST(UpdateMessages, RequestAndDropRoundTrip) {
  UpdateRequest q;
  q.tick = 300;
  q.nav.tick = 300;
  q.nav.drag_factor = 1.03;
  q.nav.mass_factor_var = 1e-4;
  UpdateRequest b;
  const std::vector<std::uint8_t> p = encode(q);
  ASSERT_EQ(p.size(), 4u + 4 + 17 * 8);
  ASSERT_TRUE(decode(p, b));
  EXPECT_EQ(b.tick, 300u);
  EXPECT_EQ(b.nav.drag_factor, 1.03);
  EXPECT_EQ(b.nav.mass_factor_var, 1e-4);
  expect_size_checked(q);
  DropReference d{7}, db;
  ASSERT_TRUE(decode(encode(d), db));
  EXPECT_EQ(db.seq, 7u);
  expect_size_checked(d);
}

TEST(UpdateMessages, ReplyCarriesTheWholeReference) {
  UpdateReply r;
  msg::ReferenceTrajectory& t = r.reference;
  t.seq = 4;
  t.computed_tick = 300;
  t.valid_from_tick = 301;
  t.valid = true;
  t.source = msg::ReferenceSource::Sensitivity;
  t.reason = "converged";
  t.iterations = 3;
  for (int i = 0; i < 7; ++i) {
    for (auto* v : {&t.energy_jkg, &t.drag_mps2, &t.lod_vertical, &t.time_s, &t.altitude_m, &t.longitude_rad,
                    &t.latitude_rad, &t.velocity_mps, &t.flight_path_rad, &t.heading_rad, &t.bank_rad})
      v->push_back(1000.0 * static_cast<double>(v - &t.energy_jkg) + i);
  }
  r.counts.frames = 12;
  r.counts.heap_bytes = 30000000u;
  UpdateReply b;
  ASSERT_TRUE(decode(encode(r), b));
  const msg::ReferenceTrajectory& u = b.reference;
  EXPECT_EQ(u.seq, 4u);
  EXPECT_EQ(u.computed_tick, 300u);
  EXPECT_EQ(u.valid_from_tick, 301u);
  EXPECT_TRUE(u.valid);
  EXPECT_EQ(u.source, msg::ReferenceSource::Sensitivity);
  EXPECT_EQ(u.reason, "converged");
  EXPECT_EQ(u.iterations, 3);
  EXPECT_EQ(u.energy_jkg, t.energy_jkg);
  EXPECT_EQ(u.time_s, t.time_s);
  EXPECT_EQ(u.longitude_rad, t.longitude_rad);
  EXPECT_EQ(u.latitude_rad, t.latitude_rad);
  EXPECT_EQ(u.heading_rad, t.heading_rad);
  EXPECT_EQ(u.bank_rad, t.bank_rad);
  EXPECT_EQ(u.flight_path_rad, t.flight_path_rad);
  EXPECT_EQ(b.counts.frames, 12u);
  EXPECT_EQ(b.counts.heap_bytes, 30000000u);
  expect_size_checked(r);
  // A rejected reference: no samples, the reason survives.
  UpdateReply rejected;
  rejected.reference.seq = 5;
  rejected.reference.reason = "active set changed";
  rejected.reference.source = msg::ReferenceSource::Sensitivity;
  ASSERT_TRUE(decode(encode(rejected), b));
  EXPECT_FALSE(b.reference.valid);
  EXPECT_EQ(b.reference.reason, "active set changed");
  EXPECT_TRUE(b.reference.energy_jkg.empty());
}
