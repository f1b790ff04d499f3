#include "parse_sections.hpp"

#include "fields.hpp"

namespace gnc::scenario::detail {
namespace {

// Reads the keys of one section (fields.hpp) into its struct; absent keys keep the defaults.
class Reader {
 public:
  explicit Reader(Section& s) : s_(s) {}

  template <class T, class K>
  void operator()(const Key& k, T& value, const K& kind) {
    kind.read(s_, k.name, value);
  }

  template <class S>
  void section(const Key& k, S& value) {
    Section child = s_.section(k.name, key_names<S>());
    Reader r(child);
    visit(r, value);
  }

 private:
  Section& s_;
};

}  // namespace

Scenario read_sections(Context& ctx, const YAML::Node& root, const std::string& default_name) {
  Section top(ctx, root, Place{1, 1}, "", key_names<Scenario>());
  Scenario s;
  s.name = default_name;
  Reader r(top);
  visit(r, s);
  return s;
}

void resolve(Scenario& s) {
  if (s.atmosphere.variant != AtmosphereVariant::Nominal)
    s.atmosphere.blend = s.atmosphere.variant == AtmosphereVariant::ColdClear ? -1.0 : 1.0;
  if (s.output.dir.empty()) s.output.dir = "out/" + s.name;
}

}  // namespace gnc::scenario::detail
