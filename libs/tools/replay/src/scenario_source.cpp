#include "gnc/replay/scenario_source.hpp"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::replay {

std::string apply_overrides(const std::string& yaml_text, const std::vector<std::string>& overrides) {
  YAML::Node root = YAML::Load(yaml_text);
  if (!root.IsMap()) throw std::invalid_argument("the scenario is not a YAML map");
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--set '" + o + "': expected key.path=value");
    const std::string key = o.substr(0, eq);
    std::vector<std::string> parts;
    for (std::size_t at = 0;;) {
      const auto dot = key.find('.', at);
      parts.push_back(key.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
      if (parts.back().empty()) throw std::invalid_argument("--set '" + o + "': empty key part");
      if (dot == std::string::npos) break;
      at = dot + 1;
    }
    YAML::Node cur = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = cur[parts[i]];
      if (!next.IsDefined() || next.IsNull()) {
        cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
        next = cur[parts[i]];
      }
      if (!next.IsMap())
        throw std::invalid_argument("--set '" + o + "': " + parts[i] + " is not a map in the scenario");
      cur.reset(next);
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument("--set '" + o + "': the value is not YAML: " + e.msg);
    }
    cur[parts.back()] = value;
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

PreparedScenario prepare_scenario(const std::string& scenario_file, const std::string* recorded_yaml,
                                  const std::vector<std::string>& overrides, const std::string& dir) {
  std::string text;
  std::string origin;
  if (!scenario_file.empty()) {
    text = scenario::dump_scenario(catalog_cache::load_resolved_scenario(scenario_file, &std::cerr));
    origin = scenario_file;
  } else if (recorded_yaml) {
    text = *recorded_yaml;
    origin = "the recording's scenario";
  } else {
    throw std::invalid_argument("the recording holds no scenario (metadata 'gnc.scenario'): give --scenario FILE");
  }
  PreparedScenario p;
  p.path = dir + "/scenario.yaml";
  {
    std::ofstream f(p.path, std::ios::binary);
    f << (overrides.empty() ? text : apply_overrides(text, overrides));
    if (!f) throw std::runtime_error(p.path + ": cannot write");
  }
  try {
    p.scenario = catalog_cache::load_resolved_scenario(p.path, &std::cerr);
  } catch (const std::exception& e) {
    const std::string with = overrides.empty() ? "" : " with the --set overrides";
    throw std::invalid_argument(origin + with + ": " + e.what());
  }
  return p;
}

}  // namespace gnc::replay
