#include "gnc/scenario/scenario_error.hpp"

#include <cstdio>

namespace gnc::scenario {
namespace {

// Control characters written as \n, \t or \xNN, so that the message stays one line.
std::string one_line(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '\n') {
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

// file:line:column: key: message, leaving out the parts that are missing.
std::string format(const std::string& file, int line, int column, const std::string& key,
                   const std::string& message) {
  std::string text = one_line(file);
  if (line > 0) text += ":" + std::to_string(line) + ":" + std::to_string(column);
  text += ": ";
  if (!key.empty()) text += one_line(key) + ": ";
  return text + one_line(message);
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, int column, std::string key,
                             const std::string& message)
    : std::runtime_error(format(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)) {}

}  // namespace gnc::scenario
