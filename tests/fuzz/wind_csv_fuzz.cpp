// Wind CSV loader (sim::WindProfile::parse_csv): csv_check.hpp; the profile (its table is private)
// is evaluated over every magnitude of altitude, both signs, and at NaN.
#include <cmath>
#include <limits>

#include "csv_check.hpp"
#include "gnc/sim/wind_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gnc::sim::WindProfile w;
  if (!gnc::fuzz::load_csv(data, size, gnc::sim::WindProfile::parse_csv, w)) return 0;
  gnc::fuzz::check(!w.calm(), "a loaded wind table is calm");
  w.at(0.0);
  w.at(std::numeric_limits<double>::quiet_NaN());
  for (int k = -5; k <= 308; ++k) {
    w.at(std::pow(10.0, k));
    w.at(-std::pow(10.0, k));
  }
  return 0;
}
