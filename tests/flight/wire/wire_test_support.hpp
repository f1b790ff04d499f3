// Shared by the wire and guest tests: reading frames back from bytes, the tracker set-up of the
// nominal on-board model, and the size check of a guest message payload.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::wire_test {

inline std::vector<wire::Frame> frames_of(const std::vector<std::uint8_t>& bytes) {
  wire::FrameDecoder d;
  d.push(bytes.data(), bytes.size());
  std::vector<wire::Frame> v;
  wire::Frame f;
  while (d.next(f)) v.push_back(f);
  return v;
}

// The tracker set-up of the nominal atmosphere and the representative aerodynamic table.
inline wire::TrackerSetup nominal_tracker_setup() {
  wire::TrackerSetup s;
  s.planet = models::Planet::guidance();
  const models::AtmosphereTable a = models::make_atmosphere(models::AtmosphereVariant::Nominal);
  s.altitude_m = a.altitudes();
  s.density_kgm3 = a.densities();
  s.sound_speed_mps = a.sound_speeds();
  const models::AeroTable aero = models::AeroTable::representative();
  s.mach = aero.machs();
  for (double m : s.mach) {
    s.cd.push_back(aero.eval(m).cd);
    s.cl.push_back(aero.eval(m).cl);
  }
  return s;
}

// The message decodes from its payload, and not from one byte more or less.
template <class M>
void expect_size_checked(const M& m) {
  std::vector<std::uint8_t> p = wire::encode(m);
  M back;
  ASSERT_TRUE(wire::decode(p, back));
  p.push_back(0);
  EXPECT_FALSE(wire::decode(p, back));
  p.pop_back();
  p.pop_back();
  EXPECT_FALSE(wire::decode(p, back));
}

}  // namespace gnc::wire_test
