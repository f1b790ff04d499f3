// An empty scenario takes every documented default (docs/scenario.md); a short one overrides
// only what it gives.
#include <gtest/gtest.h>

#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

TEST(Defaults, EmptyDocumentGivesTheDocumentedDefaults) {
  Scenario s = parse_scenario("", "dir/my_run.yaml", "/base");
  EXPECT_EQ(s.name, "my_run");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.entry.altitude_m, 120000.0);
  EXPECT_EQ(s.entry.longitude_deg, 0.0);
  EXPECT_EQ(s.entry.latitude_deg, 25.0);
  EXPECT_EQ(s.entry.velocity_mps, 5440.8);
  EXPECT_EQ(s.entry.flight_path_deg, -14.5);
  EXPECT_EQ(s.entry.heading_deg, 97.4);
  EXPECT_EQ(s.target.altitude_m, 10000.0);
  EXPECT_EQ(s.target.longitude_deg, 11.3);
  EXPECT_EQ(s.target.latitude_deg, 23.3);
  EXPECT_EQ(s.target.velocity_mps, 430.0);
  EXPECT_FALSE(s.stop.energy_jkg.has_value());
  EXPECT_EQ(s.stop.altitude_floor_m, 5000.0);
  EXPECT_EQ(s.stop.max_time_s, 2000.0);
  EXPECT_TRUE(s.planet.rotation);
  EXPECT_TRUE(s.planet.j2);
  EXPECT_EQ(s.vehicle.mass_kg, 1050.0);
  EXPECT_EQ(s.vehicle.reference_area_m2, 6.1575);
  EXPECT_EQ(s.vehicle.nose_radius_m, 0.7);
  EXPECT_EQ(s.atmosphere.table, "builtin");
  EXPECT_EQ(s.atmosphere.variant, AtmosphereVariant::Nominal);
  EXPECT_EQ(s.atmosphere.blend, 0.0);
  EXPECT_EQ(s.atmosphere.density_sine.amplitude_entry, 0.0);
  EXPECT_EQ(s.atmosphere.density_sine.amplitude_chute, 0.0);
  EXPECT_EQ(s.atmosphere.density_sine.wavelength_m, 20000.0);
  EXPECT_EQ(s.atmosphere.density_sine.phase_deg, 0.0);
  EXPECT_EQ(s.wind.model, WindModel::None);
  EXPECT_EQ(s.wind.table, "");
  EXPECT_EQ(s.wind.sine.amplitude_entry_mps, 0.0);
  EXPECT_EQ(s.wind.sine.wavelength_m, 20000.0);
  EXPECT_EQ(s.aerodynamics.table, "builtin");
  EXPECT_EQ(s.aerodynamics.cd_scale, 1.0);
  EXPECT_EQ(s.aerodynamics.cl_scale, 1.0);
  EXPECT_EQ(s.aerodynamics.cd_sine.amplitude, 0.0);
  EXPECT_EQ(s.aerodynamics.cl_sine.wavelength_mach, 5.0);
  EXPECT_EQ(s.perturbations.velocity_mps, 0.0);
  EXPECT_EQ(s.perturbations.mass_kg, 0.0);
  EXPECT_EQ(s.imu.drag_noise_mps2, 0.0);
  EXPECT_EQ(s.navigation.altitude_noise_m, 0.0);
  EXPECT_TRUE(s.navigation.ekf.enabled);
  EXPECT_EQ(s.navigation.ekf.process_noise, 1e-6);
  EXPECT_EQ(s.navigation.ekf.measurement_noise_mps2, 0.01);
  EXPECT_EQ(s.navigation.ekf.initial_variance, 0.01);
  EXPECT_EQ(s.attitude.kp, 1.0);
  EXPECT_EQ(s.attitude.ki, 0.0);
  EXPECT_EQ(s.attitude.kd, 4.0);
  EXPECT_EQ(s.attitude.max_rate_deg_s, 15.0);
  EXPECT_EQ(s.attitude.max_accel_deg_s2, 5.0);
  EXPECT_EQ(s.attitude.initial_bank_deg, 0.0);
  EXPECT_EQ(s.attitude.reversal, ReversalPath::LiftUp);
  EXPECT_EQ(s.guidance.target, GuidanceTarget::Native);
  EXPECT_EQ(s.guidance.trajectory_update.mode, UpdateMode::Fixed);
  EXPECT_EQ(s.guidance.trajectory_update.period_s, 10.0);
  EXPECT_EQ(s.guidance.trajectory_update.latency_s, 0.1);
  EXPECT_EQ(s.guidance.trajectory_update.catalog, "auto");
  EXPECT_EQ(s.guidance.trajectory_update.fixed_reference, FixedReference::Design);
  EXPECT_EQ(s.guidance.trajectory_update.catalog_planet, CatalogPlanet::NonRotating);  // Problem 6.15
  EXPECT_FALSE(s.guidance.trajectory_update.asynchronous.enabled);
  EXPECT_EQ(s.guidance.trajectory_update.asynchronous.position_error_km, 2.0);
  EXPECT_EQ(s.guidance.trajectory_update.asynchronous.drag_error_fraction, 0.02);
  EXPECT_TRUE(s.guidance.trajectory_update.sensitivity.keep_reference_crossrange);
  EXPECT_TRUE(s.guidance.trajectory_update.sensitivity.activate_bounds);
  EXPECT_TRUE(s.guidance.trajectory_update.sensitivity.partial_steps);
  EXPECT_FALSE(s.guidance.trajectory_update.sensitivity.predictor_corrector_fallback);
  EXPECT_EQ(s.guidance.open_loop.constant_bank_deg, 0.0);
  EXPECT_TRUE(s.guidance.open_loop.schedule.empty());
  EXPECT_EQ(s.guidance.tracking.rate_hz, 10.0);
  EXPECT_FALSE(s.guidance.tracking.parameters.damping.has_value());  // the tracker's default
  EXPECT_FALSE(s.guidance.tracking.parameters.relative_error.has_value());
  EXPECT_EQ(s.simulation.rate_hz, 10.0);
  EXPECT_EQ(s.simulation.rtol, 1e-12);
  EXPECT_EQ(s.simulation.atol, 1e-10);
  EXPECT_EQ(s.simulation.realtime_factor, 0.0);
  EXPECT_FALSE(s.transport.domain_id.has_value());
  EXPECT_TRUE(s.transport.interfaces.empty());
  EXPECT_TRUE(s.transport.peers.empty());
  EXPECT_EQ(s.transport.timeout_s, 30.0);
  EXPECT_EQ(s.output.dir, "out/my_run");
  EXPECT_EQ(s.output.record, "");
}

TEST(Defaults, EmptySectionsAndCommentsOnlyAreDefaults) {
  EXPECT_EQ(parse_text("# nothing\n"), parse_text(""));
  EXPECT_EQ(parse_text("vehicle:\nperturbations: {}\n"), parse_text(""));
}

TEST(Defaults, ShortScenarioOverridesOnlyWhatItGives) {
  Scenario s = parse_text("name: short\nvehicle:\n  mass_kg: 900\n");
  Scenario d = parse_text("");
  EXPECT_EQ(s.vehicle.mass_kg, 900.0);
  EXPECT_EQ(s.output.dir, "out/short");
  s.vehicle.mass_kg = d.vehicle.mass_kg;
  s.name = d.name;
  s.output.dir = d.output.dir;
  EXPECT_EQ(s, d);
}

TEST(Defaults, DefaultNameIsTheSanitisedStem) {
  EXPECT_EQ(parse_scenario("", "a/b/my run (2).yaml", ".").name, "my_run__2_");
}

TEST(Defaults, ValuesOfEveryShape) {
  Scenario s = parse_text(
      "seed: 18446744073709551615\n"
      "atmosphere: {variant: warm_dusty}\n"
      "wind: {model: constant, north_mps: -3.5, east_mps: 2}\n"
      "stop: {energy_jkg: 1.0e5}\n"
      "guidance:\n"
      "  target: leon2-qemu\n"
      "  open_loop: {bank_deg: [[0, 40], [100.5, -60]]}\n"
      "  tracking: {rate_hz: 5, parameters: {omega_per_jkg: 1.0e-6, damping: 0.8, relative_error: true}}\n"
      "transport: {domain_id: 232, interfaces: [127.0.0.1], peers: [192.168.1.2]}\n"
      "output: {record: run.mcap}\n");
  EXPECT_EQ(s.seed, UINT64_MAX);
  EXPECT_EQ(s.atmosphere.variant, AtmosphereVariant::WarmDusty);
  EXPECT_EQ(s.atmosphere.blend, 1.0);
  EXPECT_EQ(s.wind.model, WindModel::Constant);
  EXPECT_EQ(s.wind.north_mps, -3.5);
  EXPECT_EQ(s.wind.east_mps, 2.0);
  ASSERT_TRUE(s.stop.energy_jkg.has_value());
  EXPECT_EQ(*s.stop.energy_jkg, 1.0e5);
  EXPECT_EQ(s.guidance.target, GuidanceTarget::Leon2Qemu);
  ASSERT_EQ(s.guidance.open_loop.schedule.size(), 2u);
  EXPECT_EQ(s.guidance.open_loop.schedule[1].time_s, 100.5);
  EXPECT_EQ(s.guidance.open_loop.schedule[1].bank_deg, -60.0);
  EXPECT_EQ(s.guidance.tracking.rate_hz, 5.0);
  EXPECT_EQ(s.guidance.tracking.parameters.omega_per_jkg, 1.0e-6);
  EXPECT_EQ(s.guidance.tracking.parameters.damping, 0.8);
  EXPECT_EQ(s.guidance.tracking.parameters.relative_error, true);
  EXPECT_FALSE(s.guidance.tracking.parameters.feedback_limit.has_value());
  ASSERT_TRUE(s.transport.domain_id.has_value());
  EXPECT_EQ(*s.transport.domain_id, 232u);
  EXPECT_EQ(s.transport.interfaces, std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(s.transport.peers, std::vector<std::string>{"192.168.1.2"});
  EXPECT_EQ(s.output.record, "run.mcap");
  EXPECT_EQ(parse_text("atmosphere: {variant: cold_clear}\n").atmosphere.blend, -1.0);
  EXPECT_EQ(parse_text("transport: {domain_id: auto}\n").transport.domain_id, std::nullopt);
}

}  // namespace
}  // namespace gnc::scenario::test
