// Scenario parser: any text either parses or throws ScenarioError naming the file (any other
// exception escapes and is a crash); a scenario that parses dumps to YAML that parses back to an
// equal scenario (dump.hpp), and what the nodes derive from it at start-up is computed without
// undefined behaviour. Relative table paths resolve against scenarios/ (the seeds' folder).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/load.hpp"

namespace {

const std::string kName = "fuzz.yaml";
const std::string kBase = GNC_SOURCE_DIR "/scenarios";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gnc;
  const std::string text(reinterpret_cast<const char*>(data), size);
  scenario::Scenario s;
  try {
    s = scenario::parse_scenario(text, kName, kBase);
  } catch (const scenario::ScenarioError& e) {
    fuzz::check(e.file() == kName, std::string("the error names another file: ") + e.what());
    return 0;
  }
  const std::string dumped = scenario::dump_scenario(s);
  scenario::Scenario back;
  try {
    back = scenario::parse_scenario(dumped, kName, kBase);
  } catch (const scenario::ScenarioError& e) {
    fuzz::fail(std::string("the dump of a valid scenario does not parse: ") + e.what() + "\n" + dumped);
  }
  fuzz::check(back == s, "the dump parses to a different scenario:\n" + dumped);
  try {
    nodes::make_tracker_config(s);
  } catch (const std::invalid_argument&) {
  }
  scenario::stop_energy_jkg(s);
  scenario::step_s(s);
  scenario::update_period_ticks(s);
  scenario::update_latency_ticks(s);
  scenario::tracking_every_ticks(s);
  scenario::perturbed_entry(s);
  for (double t : {0.0, 1.0, 100.0, 1e4}) scenario::open_loop_bank_deg(s.guidance.open_loop, t);
  return 0;
}
