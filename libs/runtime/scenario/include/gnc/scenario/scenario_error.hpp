// The one error a bad scenario gives: "file:line:column: key.path: message" (1-based line and
// column; docs/scenario.md lists the forms).
#pragma once

#include <stdexcept>
#include <string>

namespace gnc::scenario {

class ScenarioError : public std::runtime_error {
 public:
  // line/column 0 when the error has no place in the file (e.g. the file cannot be read);
  // key empty when it names no key (e.g. a YAML syntax error).
  ScenarioError(std::string file, int line, int column, std::string key, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
};

}  // namespace gnc::scenario
