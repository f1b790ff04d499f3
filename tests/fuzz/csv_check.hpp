// Shared by the CSV harnesses: a loader either returns a table or throws std::runtime_error
// whose message starts with the file name (any other exception escapes and is a crash); a table
// it returns is evaluated where the flight evaluates it: at and between its knots and beyond both
// ends (altitudes or Mach numbers from `knots`).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_check.hpp"

namespace gnc::fuzz {

inline const std::string kCsvName = "fuzz.csv";

// The loader's result, or false after checking the error names the file.
template <class Table, class Load>
bool load_csv(const std::uint8_t* data, std::size_t size, Load load, Table& out) {
  try {
    out = load(std::string(reinterpret_cast<const char*>(data), size), kCsvName);
    return true;
  } catch (const std::runtime_error& e) {
    check(std::string(e.what()).rfind(kCsvName + ":", 0) == 0, std::string("error without the file name: ") + e.what());
    return false;
  }
}

// The points a table is evaluated at: every knot, every midpoint, and outside both ends.
inline std::vector<double> points_of(const std::vector<double>& knots) {
  std::vector<double> p;
  if (knots.empty()) return p;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    p.push_back(knots[i]);
    if (i + 1 < knots.size()) p.push_back(knots[i] + 0.5 * (knots[i + 1] - knots[i]));
  }
  const double span = knots.back() - knots.front();
  p.push_back(knots.front() - 1.0 - span);
  p.push_back(knots.back() + 1.0 + span);
  return p;
}

}  // namespace gnc::fuzz
