// The kinds of value a scenario key holds. Each kind knows, in one place, how its value is read
// and checked (at its place in the file), written back by dump_scenario, and described in the
// key table of docs/scenario.md (range and default columns). fields.hpp pairs every key with one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "enum_names.hpp"
#include "gnc/scenario/scenario.hpp"
#include "section_reader.hpp"

namespace gnc::scenario::detail {

// A double-quoted YAML string (control characters as \xNN).
std::string quoted(const std::string& s);

struct Number {
  Range range;
  void read(Section& s, const std::string& key, double& out) const { s.number(key, out, range); }
  std::string text(double v) const { return format_number(v); }
  std::string doc_default(double v) const { return format_number(v); }
  std::string doc() const { return range.doc(); }
};

// Unset = not given (null in the file).
struct OptionalNumber {
  Range range;
  void read(Section& s, const std::string& key, std::optional<double>& out) const { s.optional_number(key, out, range); }
  std::string text(const std::optional<double>& v) const { return v ? format_number(*v) : "null"; }
  std::string doc_default(const std::optional<double>& v) const { return v ? format_number(*v) : "`null`"; }
  std::string doc() const { return range.doc() + ", or `null`"; }
};

struct Integer {
  uint64_t lo = 0, hi = UINT64_MAX;
  void read(Section& s, const std::string& key, uint64_t& out) const { s.unsigned_integer(key, out, lo, hi); }
  std::string text(uint64_t v) const { return std::to_string(v); }
  std::string doc_default(uint64_t v) const { return std::to_string(v); }
  std::string doc() const { return "integer " + std::to_string(lo) + " .. " + std::to_string(hi); }
};

struct Boolean {
  void read(Section& s, const std::string& key, bool& out) const { s.boolean(key, out); }
  std::string text(bool v) const { return v ? "true" : "false"; }
  std::string doc_default(bool v) const { return text(v); }
  std::string doc() const { return "`true`, `false`"; }
};

struct OptionalBoolean {
  void read(Section& s, const std::string& key, std::optional<bool>& out) const;
  std::string text(const std::optional<bool>& v) const { return v ? (*v ? "true" : "false") : "null"; }
  std::string doc_default(const std::optional<bool>& v) const { return v ? text(v) : "`null`"; }
  std::string doc() const { return "`true`, `false`, or `null`"; }
};

// One of the enumeration's YAML spellings (enum_names.hpp).
template <class E>
struct Choice {
  void read(Section& s, const std::string& key, E& out) const { s.choice(key, out, names_of(E{})); }
  std::string text(E v) const { return to_string(v); }
  std::string doc_default(E v) const { return std::string("`") + to_string(v) + "`"; }
  std::string doc() const {
    std::string list;
    for (const auto& [name, value] : names_of(E{})) list += (list.empty() ? "`" : ", `") + name + "`";
    return list;
  }
};

struct Text {
  void read(Section& s, const std::string& key, std::string& out) const { s.string(key, out); }
  std::string text(const std::string& v) const { return quoted(v); }
  std::string doc_default(const std::string& v) const { return v.empty() ? "empty" : "`" + v + "`"; }
  std::string doc() const { return "text"; }
};

// A file path, made absolute against the scenario's folder, or the keyword (e.g. builtin or
// auto) when there is one; what names the file in messages ("CSV", "catalog").
struct Path {
  const char* keyword = nullptr;  // nullptr: a path only (empty = none)
  const char* what = "CSV";
  void read(Section& s, const std::string& key, std::string& out) const;
  std::string text(const std::string& v) const { return quoted(v); }
  std::string doc_default(const std::string& v) const { return v.empty() ? "none" : "`" + v + "`"; }
  std::string doc() const;
};

// The scenario's name: it names the output folder.
struct Name {
  void read(Section& s, const std::string& key, std::string& out) const;
  std::string text(const std::string& v) const { return quoted(v); }
  std::string doc_default(const std::string&) const { return "the file's stem"; }
  std::string doc() const { return "letters, digits, `_`, `-`, `.`; not starting with `.`"; }
};

// output.dir: empty until resolved to out/<name> (parse_sections.cpp).
struct OutputDir {
  void read(Section& s, const std::string& key, std::string& out) const;
  std::string text(const std::string& v) const { return quoted(v); }
  std::string doc_default(const std::string&) const { return "`out/<name>`"; }
  std::string doc() const { return "a folder path, not empty"; }
};

// guidance.open_loop.bank_deg: a constant bank, or [time_s, bank_deg] pairs with increasing times.
struct BankSchedule {
  Range time = at_least(0.0);
  Range bank = within(-180.0, 180.0);
  void read(Section& s, const std::string& key, OpenLoop& out) const;
  std::string text(const OpenLoop& o) const;
  std::string doc_default(const OpenLoop& o) const { return text(o); }
  std::string doc() const;
};

// transport.domain_id: auto (unset) or a DDS domain id.
struct DomainId {
  uint32_t max = 232;  // the largest id the RTPS port formula allows
  void read(Section& s, const std::string& key, std::optional<uint32_t>& out) const;
  std::string text(const std::optional<uint32_t>& v) const { return v ? std::to_string(*v) : "auto"; }
  std::string doc_default(const std::optional<uint32_t>& v) const { return v ? text(v) : "`auto`"; }
  std::string doc() const { return "`auto` or integer 0 .. " + std::to_string(max); }
};

// transport.security: ephemeral, off, or a keystore folder made by gnc security init (relative
// to the scenario's folder; it must hold gnc-keystore.json).
struct SecurityChoice {
  void read(Section& s, const std::string& key, Security& out) const;
  std::string text(const Security& v) const {
    return v.mode == SecurityMode::Keystore ? quoted(v.keystore) : std::string(to_string(v.mode));
  }
  std::string doc_default(const Security& v) const { return "`" + text(v) + "`"; }
  std::string doc() const { return "`ephemeral`, `off`, or a keystore folder"; }
};

// guidance.external: one role or a list of roles (no role twice); [] = none.
struct RoleList {
  void read(Section& s, const std::string& key, std::vector<ExternalRole>& out) const;
  std::string text(const std::vector<ExternalRole>& v) const;
  std::string doc_default(const std::vector<ExternalRole>& v) const { return "`" + text(v) + "`"; }
  std::string doc() const;
};

struct Ipv4List {
  void read(Section& s, const std::string& key, std::vector<std::string>& out) const;
  std::string text(const std::vector<std::string>& v) const;
  std::string doc_default(const std::vector<std::string>& v) const { return "`" + text(v) + "`"; }
  std::string doc() const { return "list of IPv4 addresses"; }
};

}  // namespace gnc::scenario::detail
