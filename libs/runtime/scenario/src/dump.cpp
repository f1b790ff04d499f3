#include "gnc/scenario/dump.hpp"

#include <vector>

#include "fields.hpp"

namespace gnc::scenario {
namespace {

using namespace detail;

// Writes each shown key of a section (fields.hpp) as "key: value", nested sections indented;
// a section with no key shown is written "key: {}".
class Writer {
 public:
  Writer(std::vector<std::string>& lines, int depth) : lines_(lines), depth_(depth) {}

  template <class T, class K>
  void operator()(const Key& k, const T& value, const K& kind) {
    if (k.shown) line(std::string(k.name) + ": " + kind.text(value));
  }

  template <class S>
  void section(const Key& k, S& value) {
    if (!k.shown) return;
    const size_t head = lines_.size();
    line(std::string(k.name) + ":");
    Writer w(lines_, depth_ + 1);
    visit(w, value);
    if (lines_.size() == head + 1) lines_.back() += " {}";
  }

  void line(const std::string& text) { lines_.push_back(std::string(2 * depth_, ' ') + text); }

 private:
  std::vector<std::string>& lines_;
  int depth_;
};

}  // namespace

std::string dump_scenario(const Scenario& s) {
  std::vector<std::string> lines;
  Writer w(lines, 0);
  w.line("# Fully resolved scenario (every default written out); docs/scenario.md explains the keys.");
  Scenario copy = s;  // the visit takes the fields by reference; the writer only reads them
  visit(w, copy);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

}  // namespace gnc::scenario
