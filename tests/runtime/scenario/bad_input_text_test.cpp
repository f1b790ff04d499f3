// Bad input given as text: the remaining type, range and cross-key rules, one error each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

void expect_error(const std::string& text, int line, int column, const std::string& key,
                  const std::string& message) {
  ScenarioError e = text_error(text);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  std::string where = "t.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  EXPECT_EQ(std::string(e.what()), where + (key.empty() ? "" : key + ": ") + message);
}

TEST(BadInputText, TopLevelUnknownKeyWithoutCloseMatchListsAllowedKeys) {
  ScenarioError e = text_error("name: x\nzzzzzz: 1\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.key(), "zzzzzz");
  EXPECT_NE(std::string(e.what()).find("unknown key; allowed here: name, seed, entry"), std::string::npos) << e.what();
}

TEST(BadInputText, TrajectoryUpdateKeys) {
  expect_error("guidance:\n  trajectory_update:\n    asynchronous: {position_error_km: -1}\n", 3, 39,
               "guidance.trajectory_update.asynchronous.position_error_km", "must be > 0 and <= 10000, got -1");
  expect_error("guidance:\n  trajectory_update:\n    catalog: \"\"\n", 3, 14, "guidance.trajectory_update.catalog",
               "must be auto or a catalog file path, got an empty text");
  expect_error("guidance:\n  trajectory_update:\n    fixed_reference: catalogue\n", 3, 22,
               "guidance.trajectory_update.fixed_reference",
               "must be one of design, catalog; got 'catalogue' (did you mean 'catalog'?)");
  expect_error("guidance:\n  trajectory_update:\n    catalog_planet: rotating_J2\n", 3, 21,
               "guidance.trajectory_update.catalog_planet",
               "must be one of non_rotating, rotating, rotating_j2; got 'rotating_J2' (did you mean 'rotating_j2'?)");
  expect_error("guidance:\n  trajectory_update:\n    asynchronous: {enabld: true}\n", 3, 20,
               "guidance.trajectory_update.asynchronous.enabld", "unknown key (did you mean 'enabled'?)");
  expect_error("guidance:\n  trajectory_update:\n    sensitivity: {partial_step: false}\n", 3, 19,
               "guidance.trajectory_update.sensitivity.partial_step", "unknown key (did you mean 'partial_steps'?)");
  expect_error("guidance:\n  trajectory_update:\n    sensitivity:\n      activate_bounds: no\n", 4, 24,
               "guidance.trajectory_update.sensitivity.activate_bounds", "expected true or false, got no");
}

TEST(BadInputText, ExternalRoles) {
  expect_error("guidance:\n  external: drag_trackin\n", 2, 13, "guidance.external",
               "must be trajectory_update or drag_tracking (or a list of them), got drag_trackin (did you mean "
               "'drag_tracking'?)");
  expect_error("guidance:\n  external: [drag_tracking, drag_tracking]\n", 2, 29, "guidance.external[1]",
               "names drag_tracking twice");
  expect_error("guidance:\n  target: leon2-qemu\n  external: drag_tracking\n", 3, 13, "guidance.external",
               "cannot be combined with guidance.target leon2-qemu: the LEON2 guest plays the guidance roles (give one "
               "of them)");
}

TEST(BadInputText, DragFeedbackOffWithAnEngageDrag) {
  expect_error("guidance:\n  tracking:\n    drag_feedback: false\n    parameters: {engage_drag_mps2: 2}\n", 3, 20,
               "guidance.tracking.drag_feedback",
               "false never engages the feedback; parameters.engage_drag_mps2 would be ignored, remove one of them");
}

TEST(BadInputText, ParachuteLimit) {
  expect_error("target:\n  max_dynamic_pressure_pa: 0\n", 2, 28, "target.max_dynamic_pressure_pa",
               "must be > 0 and <= 100000, got 0");
  expect_error("target:\n  max_dynamic_pressure_pa: -550\n", 2, 28, "target.max_dynamic_pressure_pa",
               "must be > 0 and <= 100000, got -550");
  expect_error("target:\n  max_dynamic_pressure_pa: 1e300\n", 2, 28, "target.max_dynamic_pressure_pa",
               "must be > 0 and <= 100000, got 1e300");
  expect_error("target:\n  max_dynamic_pressure_pa: 0.55 kPa\n", 2, 28, "target.max_dynamic_pressure_pa",
               "expected a number, got 0.55 kPa");
}

TEST(BadInputText, AttitudeReversal) {
  expect_error("attitude:\n  reversal: liftup\n", 2, 13, "attitude.reversal",
               "must be one of lift_up, shortest; got 'liftup' (did you mean 'lift_up'?)");
}

TEST(BadInputText, UnknownNestedKeySuggestion) {
  expect_error("guidance:\n  trajectory_update:\n    perod_s: 10\n", 3, 5, "guidance.trajectory_update.perod_s",
               "unknown key (did you mean 'period_s'?)");
}

TEST(BadInputText, DuplicateKey) {
  expect_error("seed: 1\nseed: 2\n", 2, 1, "seed", "duplicate key (first given at line 1)");
}

TEST(BadInputText, SecondDocument) {
  expect_error("seed: 1\n---\nseed: 2\n", 3, 1, "", "a scenario is one YAML document; found a second one here");
}

// yaml-cpp 0.7's LoadAll never returns on these (yaml-cpp issue 1040; found by the scenario fuzz
// harness): each is parsed in a child process with an alarm, so that a regression fails the test
// instead of hanging the suite while it eats memory.
TEST(BadInputText, StrayCommaIsASyntaxErrorNotAHang) {
  const std::string texts[] = {",\n", "# comment\n, x\n", std::string(",\xff" "0\0" "2..,3\n", 10)};
  for (const std::string& text : texts) {
    EXPECT_EXIT(
        {
          alarm(5);
          const ScenarioError e = text_error(text);
          const bool named = std::string(e.what()).find(":1: YAML syntax error: unexpected ','") != std::string::npos ||
                             std::string(e.what()).find(":2:1: YAML syntax error: unexpected ','") != std::string::npos;
          std::_Exit(named ? 0 : 3);
        },
        ::testing::ExitedWithCode(0), "")
        << text;
  }
  expect_error("seed: 1\n,\n", 2, 1, "", "YAML syntax error: end of map not found");
}

TEST(BadInputText, TopLevelMustBeAMapping) {
  expect_error("- 1\n- 2\n", 1, 1, "", "expected a mapping of keys, got a list");
}

TEST(BadInputText, SectionMustBeAMapping) {
  expect_error("vehicle: 1050\n", 1, 10, "vehicle", "expected a mapping of keys, got 1050");
}

TEST(BadInputText, QuotedNumberIsText) {
  expect_error("vehicle:\n  mass_kg: \"1050\"\n", 2, 12, "vehicle.mass_kg", "expected a number, got \"1050\"");
}

TEST(BadInputText, NullNumberIsReportedAtTheKey) {
  expect_error("vehicle:\n  mass_kg:\nseed: 1\n", 2, 3, "vehicle.mass_kg", "expected a number, got nothing");
}

TEST(BadInputText, InfinityAndHexAreRejected) {
  expect_error("entry:\n  heading_deg: -.inf\n", 2, 16, "entry.heading_deg", "must be a finite number, got -.inf");
  expect_error("entry:\n  heading_deg: 0x10\n", 2, 16, "entry.heading_deg", "expected a number, got 0x10");
  expect_error("entry:\n  heading_deg: 1e999\n", 2, 16, "entry.heading_deg", "expected a number, got 1e999");
}

TEST(BadInputText, BooleansAreStrictlyTrueOrFalse) {
  expect_error("planet:\n  j2: yes\n", 2, 7, "planet.j2", "expected true or false, got yes");
  expect_error("planet:\n  j2: True\n", 2, 7, "planet.j2", "expected true or false, got True");
  expect_error("planet:\n  j2: \"true\"\n", 2, 7, "planet.j2", "expected true or false, got \"true\"");
}

TEST(BadInputText, IntegersWhereIntegersAreRequired) {
  expect_error("seed: 1.5\n", 1, 7, "seed", "must be an integer in [0, 18446744073709551615], got 1.5");
  expect_error("seed: -1\n", 1, 7, "seed", "must be an integer in [0, 18446744073709551615], got -1");
  expect_error("seed: 18446744073709551616\n", 1, 7, "seed",
               "must be an integer in [0, 18446744073709551615], got 18446744073709551616");
  expect_error("transport:\n  domain_id: 7.0\n", 2, 14, "transport.domain_id",
               "must be auto or an integer in [0, 232], got 7.0");
}

TEST(BadInputText, ChoiceWithSuggestion) {
  expect_error("guidance:\n  trajectory_update:\n    mode: fixd\n", 3, 11, "guidance.trajectory_update.mode",
               "must be one of fixed, open_loop, sensitivity, predictor_corrector; got 'fixd' (did you mean 'fixed'?)");
}

TEST(BadInputText, ClosedRanges) {
  expect_error("aerodynamics:\n  cd_scale: 1.6\n", 2, 13, "aerodynamics.cd_scale", "must be in [0.5, 1.5], got 1.6");
  expect_error("atmosphere:\n  density_sine:\n    amplitude_chute: 0.95\n", 3, 22,
               "atmosphere.density_sine.amplitude_chute", "must be in [0, 0.9], got 0.95");
  expect_error("simulation:\n  rtol: 1\n", 2, 9, "simulation.rtol", "must be in [1e-15, 0.01], got 1");
}

TEST(BadInputText, BadName) {
  expect_error("name: my run\n", 1, 7, "name",
               "must be letters, digits, '_', '-' or '.' (it names the output folder), got 'my run'");
}

TEST(BadInputText, BadIpv4) {
  expect_error("transport:\n  interfaces: [127.0.0.1, 10.0.0.256]\n", 2, 27, "transport.interfaces[1]",
               "expected an IPv4 address like 127.0.0.1, got 10.0.0.256");
}

TEST(BadInputText, OpenLoopPairShape) {
  expect_error("guidance:\n  open_loop:\n    bank_deg: [[0, 40], [10]]\n", 3, 25, "guidance.open_loop.bank_deg[1]",
               "expected a [time_s, bank_deg] pair, got a list");
  expect_error("guidance:\n  open_loop:\n    bank_deg: 200\n", 3, 15, "guidance.open_loop.bank_deg",
               "must be in [-180, 180], got 200");
  expect_error("guidance:\n  open_loop:\n    bank_deg: []\n", 3, 15, "guidance.open_loop.bank_deg",
               "needs at least one [time_s, bank_deg] pair");
}

TEST(BadInputText, VariantAndBlend) {
  expect_error("atmosphere:\n  variant: cold_clear\n  blend: 0.5\n", 3, 10, "atmosphere.blend",
               "cannot be combined with atmosphere.variant: cold_clear; give one of them");
}

TEST(BadInputText, WindKeysMustMatchTheModel) {
  expect_error("wind:\n  north_mps: 5\n", 2, 14, "wind.north_mps",
               "is used with wind.model: constant only (model is none)");
  expect_error("wind:\n  model: table\n", 2, 10, "wind.model",
               "table needs wind.table: a CSV file (altitude_m, north_mps, east_mps)");
  expect_error("wind:\n  model: constant\n  sine:\n    phase_deg: 3\n", 4, 5, "wind.sine",
               "is used with wind.model: sine only (model is constant)");
  expect_error("wind:\n  model: sine\n  sine:\n    amplitude_entry_mps: -1\n", 4, 26,
               "wind.sine.amplitude_entry_mps", "must be in [0, 500], got -1");
  expect_error("wind:\n  model: sine\n  sine: {wavelength_m: 0}\n", 3, 24, "wind.sine.wavelength_m",
               "must be in [100, 1000000], got 0");
}

TEST(BadInputText, LatencyBelowOneStepNamesTheGivenKey) {
  expect_error("guidance:\n  trajectory_update:\n    latency_s: 0.05\n", 3, 16, "guidance.trajectory_update.latency_s",
               "the trajectory-update latency must be at least one simulation step (0.1 s at simulation.rate_hz 10), "
               "got 0.05 s");
}

TEST(BadInputText, CrossRuleWithTheDefaultReportsTheKeyThatWasGiven) {
  // Default latency 0.1 s is shorter than the 0.2 s step of a 5 Hz simulation.
  expect_error("simulation:\n  rate_hz: 5\n", 2, 12, "simulation.rate_hz",
               "the trajectory-update latency must be at least one simulation step (0.2 s at simulation.rate_hz 5), "
               "got 0.1 s (default)");
}

TEST(BadInputText, PeriodMustBeWholeSteps) {
  expect_error("guidance:\n  trajectory_update:\n    period_s: 10.05\n", 3, 15, "guidance.trajectory_update.period_s",
               "the trajectory-update period must be a whole number of simulation steps (0.1 s at "
               "simulation.rate_hz 10), got 10.05 s");
}

// A period of more steps than a double counts exactly (found by fuzzing: 1e61 s was converted to
// a long, undefined behaviour, and passed where the conversion gave a non-zero count) is beyond
// the key's range.
TEST(BadInputText, PeriodBeyondAnyStepCountIsRefused) {
  expect_error("guidance:\n  trajectory_update:\n    period_s: 1e61\n", 3, 15, "guidance.trajectory_update.period_s",
               "must be > 0 and <= 10000, got 1e61");
}

TEST(BadInputText, TrackingRateMustDivideTheSimulationRate) {
  expect_error("guidance:\n  tracking:\n    rate_hz: 3\n", 3, 14, "guidance.tracking.rate_hz",
               "the tracking rate must divide simulation.rate_hz 10 into whole steps, got 3 Hz");
}

TEST(BadInputText, PerturbedEntryAndMassAreChecked) {
  expect_error("perturbations:\n  altitude_m: 90000\n", 2, 15, "perturbations.altitude_m",
               "entry altitude plus perturbation must be > 0 and <= 200000, got 210000 m");
  expect_error("entry:\n  latitude_deg: 89\nperturbations:\n  latitude_deg: 2\n", 4, 17, "perturbations.latitude_deg",
               "entry latitude plus perturbation must be in [-90, 90], got 91 deg");
  expect_error("perturbations:\n  flight_path_deg: -80\n", 2, 20, "perturbations.flight_path_deg",
               "entry flight-path angle plus perturbation must be in [-90, 90], got -94.5 deg");
  expect_error("perturbations:\n  mass_kg: -1050\n", 2, 12, "perturbations.mass_kg",
               "mass plus perturbation must be > 0, got 0 kg");
}

TEST(BadInputText, TargetAndFloorOrder) {
  expect_error("target:\n  altitude_m: 130000\n", 2, 15, "target.altitude_m",
               "target altitude must be below the entry altitude 120000 m, got 130000 m");
  expect_error("stop:\n  altitude_floor_m: 12000\n", 2, 21, "stop.altitude_floor_m",
               "the altitude floor must be below target.altitude_m 10000 m, got 12000 m");
}

TEST(BadInputText, StopEnergyAboveEntryEnergy) {
  ScenarioError e = text_error("stop:\n  energy_jkg: 3.0e7\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 15);
  EXPECT_EQ(e.key(), "stop.energy_jkg");
  EXPECT_NE(std::string(e.what()).find("must be below the entry energy"), std::string::npos) << e.what();
}

TEST(BadInputText, MessagesStayOneLineAndShort) {
  ScenarioError k = text_error("\"a\\nb\": 1\n");
  EXPECT_EQ(k.key(), "a\nb");  // the key as given; what() escapes it
  EXPECT_EQ(std::string(k.what()).rfind("t.yaml:1:1: a\\nb: unknown key; allowed here: name, seed,", 0), 0u) << k.what();
  ScenarioError e = text_error("vehicle:\n  mass_kg: \"" + std::string(100, 'x') + "\"\n");
  EXPECT_EQ(std::string(e.what()),
            "t.yaml:2:12: vehicle.mass_kg: expected a number, got \"" + std::string(40, 'x') + "...\"");
}

TEST(BadInputText, TrackingParametersAreTypedKeys) {
  expect_error("guidance:\n  tracking:\n    parameters:\n      damping: 0.8\n      omega_jkg: 1e-6\n", 5, 7,
               "guidance.tracking.parameters.omega_jkg", "unknown key (did you mean 'omega_per_jkg'?)");
  EXPECT_EQ(parse_text("guidance: {tracking: {parameters: {damping: 0.8}}}").guidance.tracking.parameters.damping, 0.8);
  expect_error("guidance:\n  tracking:\n    parameters:\n      damping: .nan\n", 4, 16,
               "guidance.tracking.parameters.damping", "must be a finite number, got .nan");
  expect_error("guidance:\n  tracking:\n    parameters:\n      relative_error: 1\n", 4, 23,
               "guidance.tracking.parameters.relative_error", "expected true or false, got 1");
  // null: the tracker's default, as when the key is not given.
  EXPECT_FALSE(parse_text("guidance: {tracking: {parameters: {damping: null}}}").guidance.tracking.parameters.damping);
}

TEST(BadInputText, TabIndentationIsASyntaxError) {
  ScenarioError e = text_error("vehicle:\n\tmass_kg: 1\n");
  EXPECT_EQ(e.key(), "");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("t.yaml:2:"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace gnc::scenario::test
