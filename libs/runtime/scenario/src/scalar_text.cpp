#include "scalar_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace gnc::scenario::detail {
namespace {

bool all_digits(const std::string& s, size_t from, size_t to) {
  if (from >= to) return false;
  for (size_t i = from; i < to; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
bool is_decimal_syntax(const std::string& s) {
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t int_begin = i;
  while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  bool has_int = i > int_begin;
  bool has_frac = false;
  if (i < n && s[i] == '.') {
    ++i;
    size_t frac_begin = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    has_frac = i > frac_begin;
  }
  if (!has_int && !has_frac) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (!all_digits(s, i, n)) return false;
    i = n;
  }
  return i == n;
}

}  // namespace

std::optional<double> parse_decimal(const std::string& text) {
  if (!is_decimal_syntax(text)) return std::nullopt;
  const char* first = text.data();
  if (*first == '+') ++first;
  double v = 0.0;
  auto [end, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

bool is_nonfinite_text(const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  return s == "nan" || s == "inf" || s == "infinity";
}

std::optional<uint64_t> parse_unsigned(const std::string& text) {
  if (!all_digits(text, 0, text.size())) return std::nullopt;
  uint64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string escape_controls(const std::string& text, bool for_yaml_quotes) {
  std::string out;
  for (unsigned char c : text) {
    if (for_yaml_quotes && (c == '"' || c == '\\')) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string shorten(const std::string& text, size_t max) {
  return text.size() <= max ? text : text.substr(0, max) + "...";
}

std::string format_number(double v) {
  char buf[400];
  // Whole numbers below 1e15 in plain digits ("200000", not "2e+05"); else the shortest form.
  bool whole = std::fabs(v) < 1e15 && v == std::floor(v);
  auto [end, ec] = whole ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                         : std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;  // 400 characters always suffice for a double
  return std::string(buf, end);
}

}  // namespace gnc::scenario::detail
