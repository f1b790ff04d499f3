// Strict reading of YAML scalar text as numbers, and shortest round-trip number text.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace gnc::scenario::detail {

// A decimal number ("-14.5", "1e-6", "120000"); nullopt for anything else, also hex, ".nan",
// "inf" and values beyond the double range.
std::optional<double> parse_decimal(const std::string& text);

// True for the spellings of NaN and infinity (".nan", ".inf", "-.Inf", "nan", "inf", ...).
bool is_nonfinite_text(const std::string& text);

// Digits only, within uint64_t; nullopt otherwise.
std::optional<uint64_t> parse_unsigned(const std::string& text);

// Control characters written as \n, \t or \xNN, so that the text stays one line; with
// for_yaml_quotes also '"' and '\' escaped, for a double-quoted YAML string.
std::string escape_controls(const std::string& text, bool for_yaml_quotes = false);

// text cut to at most max characters ("..." marks the cut), for quoting input in messages.
std::string shorten(const std::string& text, size_t max = 40);

// Shortest text that reads back as exactly v (std::to_chars); whole numbers below 1e15 in
// plain digits.
std::string format_number(double v);

}  // namespace gnc::scenario::detail
