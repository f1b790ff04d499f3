#include "value_kinds.hpp"

#include <cctype>
#include <filesystem>

namespace gnc::scenario::detail {

std::string quoted(const std::string& s) { return "\"" + escape_controls(s, true) + "\""; }

void OptionalBoolean::read(Section& s, const std::string& key, std::optional<bool>& out) const {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  if (v->IsNull()) {
    out.reset();
    return;
  }
  bool b = false;
  s.boolean(key, b);
  out = b;
}

void Path::read(Section& s, const std::string& key, std::string& out) const {
  std::string text;
  s.string(key, text);
  if (!s.value(key)) return;
  const std::string expected = keyword ? std::string("must be ") + keyword + " or a " + what + " file path"
                                       : std::string("must be a ") + what + " file path";
  if (text.empty()) s.fail(key, expected + ", got an empty text");
  if (keyword && text == keyword) {
    out = text;
    return;
  }
  if (!keyword && text == "builtin") s.fail(key, expected + " (there is no builtin one here)");
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(s.context().base_dir()) / p;
  out = p.lexically_normal().string();
}

std::string Path::doc() const {
  return keyword ? std::string("`") + keyword + "` or a " + what + " file path" : std::string("a ") + what + " file path";
}

void Name::read(Section& s, const std::string& key, std::string& out) const {
  s.string(key, out);
  bool valid = !out.empty() && out[0] != '.';
  for (char c : out)
    valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!valid)
    s.fail(key, "must be letters, digits, '_', '-' or '.' (it names the output folder), got '" + shorten(out) + "'");
}

void OutputDir::read(Section& s, const std::string& key, std::string& out) const {
  s.string(key, out);
  if (s.value(key) && out.empty()) s.fail(key, "must not be empty");
}

void BankSchedule::read(Section& s, const std::string& key, OpenLoop& o) const {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  const std::string path = s.path_of(key);
  if (!v->IsSequence()) {
    o.constant_bank_deg = s.number_at(*v, s.value_place(key), path, bank);
    o.schedule.clear();
    return;
  }
  if (v->size() == 0) s.fail(key, "needs at least one [time_s, bank_deg] pair");
  o.schedule.clear();
  for (size_t i = 0; i < v->size(); ++i) {
    YAML::Node pair = (*v)[i];
    const std::string ip = path + "[" + std::to_string(i) + "]";
    const Place at = place_of(pair.Mark());
    if (!pair.IsSequence() || pair.size() != 2)
      s.context().fail(at, ip, "expected a [time_s, bank_deg] pair, got " + describe(pair));
    BankPoint b;
    b.time_s = s.number_at(pair[0], place_of(pair[0].Mark()), ip + "[0]", time);
    b.bank_deg = s.number_at(pair[1], place_of(pair[1].Mark()), ip + "[1]", bank);
    if (!o.schedule.empty() && !(b.time_s > o.schedule.back().time_s))
      s.context().fail(place_of(pair[0].Mark()), ip + "[0]",
                       "times must increase, got " + format_number(b.time_s) + " after " +
                           format_number(o.schedule.back().time_s));
    o.schedule.push_back(b);
  }
}

std::string BankSchedule::text(const OpenLoop& o) const {
  if (o.schedule.empty()) return format_number(o.constant_bank_deg);
  std::string list = "[";
  for (size_t i = 0; i < o.schedule.size(); ++i)
    list += (i ? ", [" : "[") + format_number(o.schedule[i].time_s) + ", " + format_number(o.schedule[i].bank_deg) + "]";
  return list + "]";
}

std::string BankSchedule::doc() const {
  return "a number in " + bank.doc() + " (constant bank), or a list of `[time_s, bank_deg]` pairs: times " + time.doc() +
         " and strictly increasing, banks in " + bank.doc() + ", at least one pair";
}

void DomainId::read(Section& s, const std::string& key, std::optional<uint32_t>& out) const {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  if (v->IsScalar() && v->Scalar() == "auto") {
    out.reset();
    return;
  }
  const std::optional<uint64_t> id = v->IsScalar() && v->Tag() != "!" ? parse_unsigned(v->Scalar()) : std::nullopt;
  if (!id || *id > max)
    s.fail(key, "must be auto or an integer in [0, " + std::to_string(max) + "], got " + describe(*v));
  out = static_cast<uint32_t>(*id);
}

void SecurityChoice::read(Section& s, const std::string& key, Security& out) const {
  std::string text;
  s.string(key, text);
  if (!s.value(key)) return;
  if (text == "ephemeral" || text == "off") {
    out = {text == "off" ? SecurityMode::Off : SecurityMode::Ephemeral, ""};
    return;
  }
  if (text.empty()) s.fail(key, "must be ephemeral, off or a keystore folder, got an empty text");
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(s.context().base_dir()) / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_directory(p, ec))
    s.fail(key, "must be ephemeral, off or a keystore folder; no such folder: " + p.string());
  if (!std::filesystem::exists(p / "gnc-keystore.json", ec))
    s.fail(key, "not a gnc keystore (no gnc-keystore.json; create one with gnc security init): " + p.string());
  out = {SecurityMode::Keystore, p.string()};
}

namespace {

bool valid_ipv4(const std::string& t) {
  int parts = 0;
  size_t i = 0;
  while (true) {
    size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    if (i == start || i - start > 3 || std::stoi(t.substr(start, i - start)) > 255) return false;
    ++parts;
    if (i == t.size()) return parts == 4;
    if (t[i] != '.' || parts == 4) return false;
    ++i;
  }
}

}  // namespace

void RoleList::read(Section& s, const std::string& key, std::vector<ExternalRole>& out) const {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  out.clear();
  if (v->IsNull()) return;
  const std::string path = s.path_of(key);
  auto one = [&](const YAML::Node& e, const std::string& at) {
    std::vector<std::string> names;
    for (const auto& [name, role] : external_role_names()) {
      names.push_back(name);
      if (e.IsScalar() && e.Scalar() == name) {
        for (ExternalRole r : out)
          if (r == role) s.context().fail(place_of(e.Mark()), at, "names " + name + " twice");
        out.push_back(role);
        return;
      }
    }
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : " or ") + n;
    s.context().fail(place_of(e.Mark()), at,
                     "must be " + list + " (or a list of them), got " + describe(e) +
                         (e.IsScalar() ? did_you_mean(e.Scalar(), names) : ""));
  };
  if (!v->IsSequence()) return one(*v, path);
  for (size_t i = 0; i < v->size(); ++i) one((*v)[i], path + "[" + std::to_string(i) + "]");
}

std::string RoleList::text(const std::vector<ExternalRole>& v) const {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::string(to_string(v[i]));
  return out + "]";
}

std::string RoleList::doc() const {
  std::string list;
  for (const auto& [name, role] : external_role_names()) list += (list.empty() ? "`" : " or `") + name + "`";
  return list + ", or a list of them";
}

void Ipv4List::read(Section& s, const std::string& key, std::vector<std::string>& out) const {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  out.clear();
  if (v->IsNull()) return;
  if (!v->IsSequence()) s.fail(key, "expected a list of IPv4 addresses, got " + describe(*v));
  for (size_t i = 0; i < v->size(); ++i) {
    YAML::Node e = (*v)[i];
    const std::string path = s.path_of(key) + "[" + std::to_string(i) + "]";
    if (!e.IsScalar() || !valid_ipv4(e.Scalar()))
      s.context().fail(place_of(e.Mark()), path, "expected an IPv4 address like 127.0.0.1, got " + describe(e));
    out.push_back(e.Scalar());
  }
}

std::string Ipv4List::text(const std::vector<std::string>& v) const {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

}  // namespace gnc::scenario::detail
