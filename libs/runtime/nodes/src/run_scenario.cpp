#include "gnc/nodes/run_scenario.hpp"

#include <iostream>
#include <stdexcept>

#include "gnc/nodes/catalog_cache.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::nodes {

scenario::Scenario load_run_scenario(const std::string& path) {
  scenario::KeyPlaces places;
  scenario::Scenario s = scenario::load_scenario(path, &places);
  try {
    make_tracker_config(s);
  } catch (const std::invalid_argument& e) {
    throw places.error("guidance.tracking.parameters", e.what());
  }
  // A catalog `auto` is prepared here (once, cached), before any node process starts.
  if (scenario::uses_catalog(s.guidance.trajectory_update)) {
    try {
      s.guidance.trajectory_update.catalog = resolve_catalog(s, &std::cerr).string();
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
  return s;
}

}  // namespace gnc::nodes
