#include "gnc/scenario/load.hpp"

#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "gnc/input_file/input_file.hpp"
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

// Where the first documents of a YAML stream start and where their root nodes are.
class DocumentMarks : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark start, root;
    bool has_root = false;
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& m) override { documents.push_back({m, m, false}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (documents.back().has_root) return;
    documents.back().root = m;
    documents.back().has_root = true;
  }
};

[[noreturn]] void syntax_error(const std::string& file, const YAML::Mark& mark, const std::string& what) {
  const int line = mark.is_null() ? 0 : mark.line + 1;
  const int column = mark.is_null() ? 0 : mark.column + 1;
  throw ScenarioError(file, line, column, "", "YAML syntax error: " + what);
}

// The one document of the text. YAML::LoadAll is not used: in yaml-cpp 0.7 it never returns on a
// text with a token that no document can start with (a ',' at the top: yaml-cpp issue 1040),
// piling up empty documents that consume nothing. Here the first two documents are looked at
// through the parser's events, and a second one that starts where the first started is that case.
YAML::Node one_document(const std::string& text, const std::string& file) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentMarks marks;
    while (marks.documents.size() < 2 && parser.HandleNextDocument(marks)) {
    }
    if (marks.documents.size() == 2) {
      const DocumentMarks::Document& first = marks.documents[0];
      const DocumentMarks::Document& second = marks.documents[1];
      if (second.start.pos == first.start.pos) {
        const std::size_t at = static_cast<std::size_t>(second.start.pos);
        const unsigned char c = at < text.size() ? static_cast<unsigned char>(text[at]) : 0;
        syntax_error(file, second.start, std::isprint(c) ? std::string("unexpected '") + static_cast<char>(c) + "'"
                                                         : std::string("unexpected text"));
      }
      throw ScenarioError(file, second.root.line + 1, second.root.column + 1, "",
                          "a scenario is one YAML document; found a second one here");
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    syntax_error(file, e.mark, e.msg);
  }
}

}  // namespace

ScenarioError KeyPlaces::error(const std::string& key, const std::string& message) const {
  detail::Context ctx(file_, "");
  for (const auto& [k, p] : places_) ctx.places()[k] = detail::Place{p.first, p.second};
  return ctx.key_error(key, message);
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name_for_messages,
                        const std::string& base_dir, KeyPlaces* places) {
  const YAML::Node document = one_document(yaml_text, file_name_for_messages);
  std::error_code ec;
  std::filesystem::path base = std::filesystem::absolute(base_dir.empty() ? "." : base_dir, ec);
  detail::Context ctx(file_name_for_messages, base.lexically_normal().string());
  Scenario s = detail::read_sections(ctx, document, default_name(file_name_for_messages));
  detail::validate(ctx, s);
  detail::resolve(s);
  if (places) {
    std::map<std::string, std::pair<int, int>> given;
    for (const auto& [k, p] : ctx.places()) given[k] = {p.line, p.column};
    *places = KeyPlaces(file_name_for_messages, std::move(given));
  }
  return s;
}

Scenario load_scenario(const std::string& path, KeyPlaces* places) {
  std::string text;
  try {
    text = input_file::read(path, input_file::Kind::Scenario);  // a regular file within the size limit
  } catch (const input_file::Error& e) {
    throw ScenarioError(path, 0, 0, "", e.reason());
  }
  std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scenario(text, path, dir, places);
}

}  // namespace gnc::scenario
