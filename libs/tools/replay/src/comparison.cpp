#include "gnc/replay/comparison.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

#include "gnc/replay/message_fields.hpp"

namespace gnc::replay {

namespace {

bool same_number(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || a == b; }

std::string aggregate_name(const std::string& field) {
  const auto b = field.find('[');
  return b == std::string::npos ? field : field.substr(0, b) + "[]";
}

std::string tick_text(std::int64_t g) {
  if (g == kStartGroup) return "start-up";
  if (g == kEndGroup) return "end of run";
  return std::to_string(g);
}

std::string value_text(const Field& f) {
  if (f.is_text) return "'" + f.text + "'";
  std::ostringstream s;
  s.precision(17);
  s << f.number;
  return s.str();
}

void note_first(Comparison& c, std::int64_t group, const std::string& detail) {
  if (c.first_tick && *c.first_tick <= group) return;
  c.first_tick = group;
  c.first_detail = detail;
}

void compare_pair(Comparison& c, const msg::Message& rec, const msg::Message& rep) {
  const std::string topic = msg::topic_name(msg::topic_of(rec));
  ++c.compared;
  ++c.compared_by_topic[topic];
  const std::vector<Field> a = fields_of(rec), b = fields_of(rep);
  bool differs = false;
  std::string first;
  std::map<std::string, bool> counted;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const bool both = i < a.size() && i < b.size() && a[i].name == b[i].name;
    const std::string name = topic + "." + aggregate_name(i < a.size() ? a[i].name : b[i].name);
    bool d = !both;
    double abs = 0.0;
    if (both) {
      d = a[i].is_text ? a[i].text != b[i].text : !same_number(a[i].number, b[i].number);
      if (!a[i].is_text && d) abs = std::fabs(b[i].number - a[i].number);
    }
    if (!d) continue;
    FieldDifference& fd = c.fields[name];
    if (!std::isnan(abs)) fd.max_abs = std::max(fd.max_abs, abs);
    if (!counted[name]) ++fd.samples;
    counted[name] = true;
    if (!differs && both) first = topic + "." + a[i].name + ": recorded " + value_text(a[i]) + ", replayed " + value_text(b[i]);
    if (!differs && !both) first = topic + ": the samples have different members (array lengths differ)";
    differs = true;
  }
  if (!differs) return;
  ++c.differing;
  note_first(c, tick_group(rec), first);
}

}  // namespace

Comparison compare_outputs(const std::vector<msg::Message>& recorded, const std::vector<msg::Message>& replayed) {
  std::array<std::vector<const msg::Message*>, msg::kTopicCount> rec, rep;
  for (const msg::Message& m : recorded) rec[m.index()].push_back(&m);
  for (const msg::Message& m : replayed) rep[m.index()].push_back(&m);
  Comparison c;
  for (int t = 0; t < msg::kTopicCount; ++t) {
    const std::size_t n = std::min(rec[t].size(), rep[t].size());
    for (std::size_t i = 0; i < n; ++i) compare_pair(c, *rec[t][i], *rep[t][i]);
    const char* topic = msg::topic_name(static_cast<msg::Topic>(t));
    for (std::size_t i = n; i < rec[t].size(); ++i) {
      ++c.missing;
      note_first(c, tick_group(*rec[t][i]), std::string(topic) + ": recorded sample " + std::to_string(i + 1) +
                                                  " was not produced");
    }
    if (rep[t].size() > n) {
      c.extra += rep[t].size() - n;
      note_first(c, tick_group(*rep[t][n]), std::string(topic) + ": produced more samples than recorded (" +
                                                 std::to_string(rep[t].size()) + " > " + std::to_string(n) + ")");
    }
  }
  return c;
}

std::string comparison_text(const Comparison& c) {
  std::ostringstream s;
  s << "compared   " << c.compared << " samples (";
  bool sep = false;
  for (const auto& [t, n] : c.compared_by_topic) {
    s << (sep ? ", " : "") << t << " " << n;
    sep = true;
  }
  s << ")\n";
  s << "differing  " << c.differing << "   missing " << c.missing << "   extra " << c.extra << "\n";
  if (c.identical()) {
    s << "result     identical: no field differs\n";
    return s.str();
  }
  s << "first differing tick " << tick_text(*c.first_tick) << ": " << c.first_detail << "\n";
  s << "field                                              max |diff|      samples\n";
  for (const auto& [name, d] : c.fields) {
    std::ostringstream line;
    line.precision(6);
    line << name;
    std::string l = line.str();
    if (l.size() < 50) l.resize(50, ' ');
    std::ostringstream v;
    v.precision(6);
    v << d.max_abs;
    std::string vs = v.str();
    if (vs.size() < 15) vs.resize(15, ' ');
    s << l << " " << vs << " " << d.samples << "\n";
  }
  s << "result     different\n";
  return s.str();
}

}  // namespace gnc::replay
