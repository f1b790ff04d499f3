// Aerodynamics CSV loader (models::parse_aero_csv): csv_check.hpp.
#include "csv_check.hpp"
#include "gnc/models/csv_loaders.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gnc::models::AeroTable t;
  if (!gnc::fuzz::load_csv(data, size, gnc::models::parse_aero_csv, t)) return 0;
  for (double m : gnc::fuzz::points_of(t.machs())) t.eval(m);
  return 0;
}
