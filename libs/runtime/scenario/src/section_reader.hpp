// Reading one YAML mapping of a scenario: keys checked against the allowed names (unknown and
// duplicate keys are errors), values checked for type and range, every place recorded so that
// later cross-key rules can name file:line:column too.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gnc/scenario/scenario_error.hpp"
#include "scalar_text.hpp"
#include "suggest.hpp"

namespace gnc::scenario::detail {

struct Place {
  int line = 0;  // 1-based; 0 = nowhere in the file
  int column = 0;
};
Place place_of(const YAML::Mark& m);

// The places of the keys and sections a scenario gave, by key path ("vehicle.mass_kg").
using SourceMap = std::map<std::string, Place>;

// The file being read: its name for messages, the folder relative paths resolve against, and
// the places found so far.
class Context {
 public:
  Context(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}
  [[noreturn]] void fail(Place at, const std::string& key, const std::string& message) const;
  // At the place of the key path if the scenario gave it, else of its nearest given parent
  // section, else line 1.
  [[noreturn]] void fail_key(const std::string& key, const std::string& message) const;
  ScenarioError key_error(const std::string& key, const std::string& message) const;
  bool given(const std::string& key) const { return places_.count(key) > 0; }
  const std::string& file() const { return file_; }
  const std::string& base_dir() const { return base_dir_; }
  SourceMap& places() { return places_; }
  const SourceMap& places() const { return places_; }

 private:
  std::string file_;
  std::string base_dir_;
  SourceMap places_;
};

// An interval of allowed values; describe() gives "must be > 0", "must be in [0, 0.9]", ...
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  std::string describe() const;  // for messages: "must be > 0 and <= 200000"
  std::string doc() const;       // for the key table: "(0, 200000]", "> 0", "any"
};
Range any_value();
Range greater_than(double lo);
Range at_least(double lo);
Range within(double lo, double hi);        // [lo, hi]
Range above_up_to(double lo, double hi);   // (lo, hi]

// "a list", "a mapping", "nothing", or the scalar text.
std::string describe(const YAML::Node& n);

class Section {
 public:
  // node may be a mapping or null (an empty section); anything else is an error at `at`.
  Section(Context& ctx, const YAML::Node& node, Place at, std::string path,
          std::vector<std::string> allowed);

  // The nested section under key (empty if absent), with the allowed keys.
  Section section(const std::string& key, std::vector<std::string> allowed);
  // The nested section under key whose keys are free names (still no duplicates).
  Section free_section(const std::string& key);

  // The keys given, in file order.
  std::vector<std::string> keys() const;

  // Typed reads: out is left as it is (the default) when the key is absent.
  void number(const std::string& key, double& out, const Range& r);
  void optional_number(const std::string& key, std::optional<double>& out, const Range& r);
  void unsigned_integer(const std::string& key, uint64_t& out, uint64_t lo, uint64_t hi);
  void boolean(const std::string& key, bool& out);
  void string(const std::string& key, std::string& out);
  template <class E>
  void choice(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& options);

  // Raw access for values of a special shape.
  const YAML::Node* value(const std::string& key) const;  // nullptr when absent
  Place value_place(const std::string& key) const;         // the value's place (the key's if null)
  std::string path_of(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  Context& context() { return ctx_; }

  // Number checks on a node of this section's key (e.g. a list element at key path `path`).
  double number_at(const YAML::Node& n, Place at, const std::string& path, const Range& r) const;

 private:
  struct Entry {
    std::string key;
    Place key_place;
    YAML::Node value;
  };
  Section(Context& ctx, const YAML::Node& node, Place at, std::string path,
          const std::vector<std::string>* allowed);
  const Entry* find(const std::string& key) const;

  Context& ctx_;
  std::string path_;
  Place place_;
  std::vector<Entry> entries_;
};

template <class E>
void Section::choice(const std::string& key, E& out, const std::vector<std::pair<std::string, E>>& options) {
  std::string text;
  string(key, text);
  if (!value(key)) return;
  std::vector<std::string> names;
  for (const auto& [name, v] : options) {
    if (name == text) {
      out = v;
      return;
    }
    names.push_back(name);
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  fail(key, "must be one of " + list + "; got '" + shorten(text) + "'" + did_you_mean(text, names));
}

}  // namespace gnc::scenario::detail
