#include "gnc/nodes/run_scenario.hpp"

#include <stdexcept>

#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::nodes {

scenario::Scenario load_run_scenario(const std::string& path, scenario::KeyPlaces* given) {
  scenario::KeyPlaces places;
  scenario::Scenario s = scenario::load_scenario(path, &places);
  if (given) *given = places;
  try {
    make_tracker_config(s);
  } catch (const std::invalid_argument& e) {
    throw places.error("guidance.tracking.parameters", e.what());
  }
  return s;
}

}  // namespace gnc::nodes
