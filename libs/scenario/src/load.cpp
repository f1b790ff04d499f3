#include "gnc/scenario/load.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "parse_sections.hpp"
#include "validate.hpp"

namespace gnc::scenario {
namespace {

// The file stem with anything but letters, digits, '_', '-' and '.' replaced by '_'.
std::string default_name(const std::string& file) {
  std::string stem = std::filesystem::path(file).stem().string();
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  if (stem.empty() || stem[0] == '.') stem = "scenario" + stem;
  return stem;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name_for_messages,
                        const std::string& base_dir, const LoadOptions& options) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    int column = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw ScenarioError(file_name_for_messages, line, column, "", "YAML syntax error: " + e.msg);
  }
  if (docs.size() > 1)
    throw ScenarioError(file_name_for_messages, docs[1].Mark().line + 1, docs[1].Mark().column + 1, "",
                        "a scenario is one YAML document; found a second one here");
  std::error_code ec;
  std::filesystem::path base = std::filesystem::absolute(base_dir.empty() ? "." : base_dir, ec);
  detail::Context ctx(file_name_for_messages, base.lexically_normal().string(), options.tracking_parameter_names);
  Scenario s = detail::read_sections(ctx, docs.empty() ? YAML::Node() : docs[0], default_name(file_name_for_messages));
  detail::validate(ctx, s);
  return s;
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "", "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path, 0, 0, "", "cannot read the scenario file");
  std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scenario(text.str(), path, dir, options);
}

}  // namespace gnc::scenario
