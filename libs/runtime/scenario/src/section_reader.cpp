#include "section_reader.hpp"

#include <cmath>

#include "gnc/scenario/scenario_error.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario::detail {

Place place_of(const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void Context::fail(Place at, const std::string& key, const std::string& message) const {
  throw ScenarioError(file_, at.line, at.column, key, message);
}

ScenarioError Context::key_error(const std::string& key, const std::string& message) const {
  for (std::string k = key;;) {
    auto it = places_.find(k);
    if (it != places_.end()) return ScenarioError(file_, it->second.line, it->second.column, key, message);
    const size_t dot = k.rfind('.');
    if (dot == std::string::npos) return ScenarioError(file_, 1, 1, key, message);
    k.resize(dot);
  }
}

void Context::fail_key(const std::string& key, const std::string& message) const { throw key_error(key, message); }

bool Range::contains(double v) const {
  bool above = lo_open ? v > lo : v >= lo;
  bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string l = format_number(lo), h = format_number(hi);
  if (has_lo && has_hi && !lo_open && !hi_open) return "must be in [" + l + ", " + h + "]";
  std::string text;
  if (has_lo) text = std::string("must be ") + (lo_open ? "> " : ">= ") + l;
  if (has_hi) text += (has_lo ? " and " : "must be ") + std::string(hi_open ? "< " : "<= ") + h;
  return text;
}

std::string Range::doc() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  const std::string l = format_number(lo), h = format_number(hi);
  if (has_lo && has_hi) return (lo_open ? "(" : "[") + l + ", " + h + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + l;
  if (has_hi) return (hi_open ? "< " : "<= ") + h;
  return "any";
}

Range any_value() { return {}; }
Range greater_than(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
Range within(double lo, double hi) { return {lo, hi, false, false}; }
Range above_up_to(double lo, double hi) { return {lo, hi, true, false}; }

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return n.Tag() == "!" ? "\"" + shorten(n.Scalar()) + "\"" : shorten(n.Scalar());
    default: return "nothing";
  }
}

Section::Section(Context& ctx, const YAML::Node& node, Place at, std::string path,
                 std::vector<std::string> allowed)
    : Section(ctx, node, at, std::move(path), &allowed) {}

Section::Section(Context& ctx, const YAML::Node& node, Place at, std::string path,
                 const std::vector<std::string>* allowed)
    : ctx_(ctx), path_(std::move(path)), place_(at) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap())
    ctx_.fail(at, path_, "expected a mapping of keys, got " + describe(node));
  for (const auto& pair : node) {  // *iterator is a value: no reference into a temporary
    const YAML::Node& k = pair.first;
    Place kp = place_of(k.Mark());
    if (!k.IsScalar()) ctx_.fail(kp, path_, "keys must be plain names, got " + describe(k));
    const std::string& key = k.Scalar();
    std::string full = path_of(shorten(key));
    if (const Entry* e = find(key))
      ctx_.fail(kp, full, "duplicate key (first given at line " + std::to_string(e->key_place.line) + ")");
    bool known = allowed == nullptr;
    for (size_t i = 0; allowed && i < allowed->size(); ++i) known = known || (*allowed)[i] == key;
    if (!known) {
      std::string hint = did_you_mean(key, *allowed);
      if (hint.empty()) {
        std::string list;
        for (const std::string& a : *allowed) list += (list.empty() ? "" : ", ") + a;
        hint = "; allowed here: " + list;
      }
      ctx_.fail(kp, full, "unknown key" + hint);
    }
    entries_.push_back({key, kp, pair.second});
    ctx_.places()[full] = value_place(key);
  }
}

const Section::Entry* Section::find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::string Section::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const YAML::Node* Section::value(const std::string& key) const {
  const Entry* e = find(key);
  return e ? &e->value : nullptr;
}

Place Section::value_place(const std::string& key) const {
  const Entry* e = find(key);
  if (!e) return place_;
  if (e->value.IsNull()) return e->key_place;  // a null value's mark is the next token
  Place p = place_of(e->value.Mark());
  return p.line ? p : e->key_place;
}

void Section::fail(const std::string& key, const std::string& message) const {
  ctx_.fail(value_place(key), path_of(key), message);
}

Section Section::section(const std::string& key, std::vector<std::string> allowed) {
  const YAML::Node* v = value(key);
  return Section(ctx_, v ? *v : YAML::Node(), value_place(key), path_of(key), std::move(allowed));
}

Section Section::free_section(const std::string& key) {
  const YAML::Node* v = value(key);
  return Section(ctx_, v ? *v : YAML::Node(), value_place(key), path_of(key), nullptr);
}

std::vector<std::string> Section::keys() const {
  std::vector<std::string> k;
  for (const Entry& e : entries_) k.push_back(e.key);
  return k;
}

double Section::number_at(const YAML::Node& n, Place at, const std::string& path, const Range& r) const {
  if (!n.IsScalar() || n.Tag() == "!") ctx_.fail(at, path, "expected a number, got " + describe(n));
  const std::string& text = n.Scalar();
  if (is_nonfinite_text(text)) ctx_.fail(at, path, "must be a finite number, got " + text);
  std::optional<double> v = parse_decimal(text);
  if (!v) ctx_.fail(at, path, "expected a number, got " + shorten(text));
  if (!r.contains(*v)) ctx_.fail(at, path, r.describe() + ", got " + shorten(text));
  return *v;
}

void Section::number(const std::string& key, double& out, const Range& r) {
  if (const YAML::Node* v = value(key)) out = number_at(*v, value_place(key), path_of(key), r);
}

void Section::optional_number(const std::string& key, std::optional<double>& out, const Range& r) {
  const YAML::Node* v = value(key);
  if (!v) return;
  if (v->IsNull()) {
    out.reset();
    return;
  }
  out = number_at(*v, value_place(key), path_of(key), r);
}

void Section::unsigned_integer(const std::string& key, uint64_t& out, uint64_t lo, uint64_t hi) {
  const YAML::Node* v = value(key);
  if (!v) return;
  std::string range = "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!v->IsScalar() || v->Tag() == "!") fail(key, range + ", got " + describe(*v));
  std::optional<uint64_t> i = parse_unsigned(v->Scalar());
  if (!i || *i < lo || *i > hi) fail(key, range + ", got " + shorten(v->Scalar()));
  out = *i;
}

void Section::boolean(const std::string& key, bool& out) {
  const YAML::Node* v = value(key);
  if (!v) return;
  bool plain = v->IsScalar() && v->Tag() != "!";
  if (plain && v->Scalar() == "true") {
    out = true;
  } else if (plain && v->Scalar() == "false") {
    out = false;
  } else {
    fail(key, "expected true or false, got " + describe(*v));
  }
}

void Section::string(const std::string& key, std::string& out) {
  const YAML::Node* v = value(key);
  if (!v) return;
  if (!v->IsScalar()) fail(key, "expected a text value, got " + describe(*v));
  out = v->Scalar();
}

}  // namespace gnc::scenario::detail
