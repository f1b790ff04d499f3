// dump_scenario then parse_scenario gives the same Scenario, for defaults and for a scenario
// that sets every key to a non-default value.
#include <gtest/gtest.h>

#include "expect_error.hpp"
#include "gnc/scenario/dump.hpp"

namespace gnc::scenario::test {
namespace {

const std::string kData = GNC_SCENARIO_TEST_DATA;

Scenario round_trip(const Scenario& s) { return parse_scenario(dump_scenario(s), "dumped.yaml", "/nowhere"); }

TEST(Dump, DefaultsRoundTrip) {
  Scenario s = parse_text("");
  EXPECT_EQ(round_trip(s), s) << dump_scenario(s);
}

TEST(Dump, EveryKeyChangedRoundTrips) {
  Scenario s = parse_scenario(
      "name: \"every-key.v2\"\nseed: 12345678901234567890\n"
      "entry: {altitude_m: 119999.5, longitude_deg: 1.25, latitude_deg: 24.9, velocity_mps: 5441.1,"
      " flight_path_deg: -14.45, heading_deg: 97.3}\n"
      "target: {altitude_m: 9000, longitude_deg: 11.1, latitude_deg: 23.1, velocity_mps: 440,"
      " max_dynamic_pressure_pa: 612.5}\n"
      "stop: {energy_jkg: 130000.125, altitude_floor_m: 4000, max_time_s: 1500}\n"
      "planet: {rotation: false, j2: false}\n"
      "vehicle: {mass_kg: 1049.9, reference_area_m2: 6.2, nose_radius_m: 0.69}\n"
      "atmosphere: {table: tables/atmosphere.csv, density_sine: {amplitude_entry: 0.1, amplitude_chute: 0.05,"
      " wavelength_m: 15000, phase_deg: 30}}\n"
      "wind: {model: table, table: tables/wind.csv}\n"
      "aerodynamics: {table: tables/aerodynamics.csv, cd_scale: 1.05, cl_scale: 0.95,"
      " cd_sine: {amplitude: 0.02, wavelength_mach: 4, phase_deg: 10},"
      " cl_sine: {amplitude: 0.03, wavelength_mach: 6, phase_deg: -10}}\n"
      "perturbations: {altitude_m: 100, longitude_deg: 0.01, latitude_deg: -0.01, velocity_mps: 1.5,"
      " flight_path_deg: 0.1, heading_deg: -0.1, mass_kg: 5}\n"
      "imu: {drag_noise_mps2: 0.001, lift_noise_mps2: 0.002}\n"
      "navigation: {altitude_noise_m: 10, position_noise_deg: 0.001, velocity_noise_mps: 0.1,"
      " angle_noise_deg: 0.01, ekf: {enabled: false, process_noise: 2e-6, measurement_noise_mps2: 0.02,"
      " initial_variance: 0.04}}\n"
      "attitude: {kp: 1.1, ki: 0.01, kd: 1.2, max_rate_deg_s: 20, max_accel_deg_s2: 6, initial_bank_deg: -30,\n"
      "           reversal: shortest}\n"
      "guidance: {target: leon2-qemu, trajectory_update: {mode: open_loop, period_s: 5, latency_s: 0.2,"
      " catalog: cat.gnccat, fixed_reference: catalog,"
      " asynchronous: {enabled: true, position_error_km: 3.5, drag_error_fraction: 0.125},"
      " sensitivity: {keep_reference_crossrange: false, activate_bounds: false, partial_steps: false}},"
      " open_loop: {bank_deg: [[0, 40], [60.5, 70.25]]}, tracking: {rate_hz: 5, drag_feedback: false, parameters: {damping: 0.3, bank_max_deg: 160.5, relative_error: false}}}\n"
      "simulation: {rate_hz: 10, rtol: 1e-9, atol: 1e-7, realtime_factor: 1}\n"
      "transport: {domain_id: 17, interfaces: [127.0.0.1], peers: [127.0.0.2, 10.1.2.3], timeout_s: 12.5}\n"
      "output: {dir: \"runs/a \\\"quoted\\\" dir\", record: rec.mcap}\n",
      "every.yaml", kData);
  EXPECT_EQ(s.output.dir, "runs/a \"quoted\" dir");
  Scenario back = round_trip(s);
  EXPECT_EQ(back, s) << dump_scenario(s);
  EXPECT_EQ(dump_scenario(back), dump_scenario(s));
}

TEST(Dump, PredictorCorrectorFallbackRoundTrips) {
  Scenario s = parse_text("guidance: {trajectory_update: {mode: sensitivity, sensitivity: {predictor_corrector_fallback: true}}}\n");
  EXPECT_TRUE(s.guidance.trajectory_update.sensitivity.predictor_corrector_fallback);
  Scenario back = round_trip(s);
  EXPECT_EQ(back, s) << dump_scenario(s);
  EXPECT_TRUE(back.guidance.trajectory_update.sensitivity.predictor_corrector_fallback);
}

TEST(Dump, ExternalRolesRoundTrip) {
  Scenario s = parse_text("guidance: {external: [trajectory_update, drag_tracking]}\n");
  ASSERT_EQ(s.guidance.external.size(), 2u);
  EXPECT_EQ(s.guidance.external[1], ExternalRole::DragTracking);
  EXPECT_EQ(round_trip(s), s) << dump_scenario(s);
  EXPECT_EQ(parse_text("guidance: {external: drag_tracking}\n").guidance.external,
            std::vector<ExternalRole>{ExternalRole::DragTracking});
  Scenario c = parse_text("");
  add_external_role(c, "drag_tracking");
  add_external_role(c, "drag_tracking");  // once
  EXPECT_EQ(c.guidance.external, std::vector<ExternalRole>{ExternalRole::DragTracking});
  EXPECT_THROW(add_external_role(c, "pilot"), std::invalid_argument);
}

TEST(Dump, VariantAndConstantWindRoundTrip) {
  Scenario s = parse_text("atmosphere: {variant: cold_clear}\nwind: {model: constant, north_mps: 1e-17}\n"
                          "guidance: {open_loop: {bank_deg: 0.1}}\n");
  EXPECT_EQ(round_trip(s), s) << dump_scenario(s);
}

TEST(Dump, SineWindRoundTrip) {
  Scenario s = parse_text(
      "wind: {model: sine, sine: {amplitude_entry_mps: 187.5, amplitude_chute_mps: 0.1, wavelength_m: 12345.6,"
      " phase_deg: -30, direction_deg: 271}}\n");
  const Scenario back = round_trip(s);
  EXPECT_EQ(back, s) << dump_scenario(s);
  EXPECT_EQ(back.wind.sine.amplitude_chute_mps, 0.1);
  EXPECT_EQ(back.wind.sine.direction_deg, 271.0);
}

TEST(Dump, ShortestNumbersReadBackExactly) {
  Scenario s = parse_text("entry: {velocity_mps: 5440.800000000001}\nvehicle: {mass_kg: 0.1}\n");
  EXPECT_NE(s.entry.velocity_mps, 5440.8);
  EXPECT_EQ(round_trip(s).entry.velocity_mps, s.entry.velocity_mps);
  EXPECT_NE(dump_scenario(s).find("mass_kg: 0.1\n"), std::string::npos);
}

}  // namespace
}  // namespace gnc::scenario::test
