#include "gnc/scenario/scenario_error.hpp"

#include "scalar_text.hpp"

namespace gnc::scenario {
namespace {

// file:line:column: key: message, leaving out the parts that are missing.
std::string format(const std::string& file, int line, int column, const std::string& key,
                   const std::string& message) {
  std::string text = detail::escape_controls(file);
  if (line > 0) text += ":" + std::to_string(line) + ":" + std::to_string(column);
  text += ": ";
  if (!key.empty()) text += detail::escape_controls(key) + ": ";
  return text + detail::escape_controls(message);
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
