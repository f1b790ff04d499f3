// Atmosphere CSV loader (models::parse_atmosphere_csv): csv_check.hpp.
#include "csv_check.hpp"
#include "gnc/models/csv_loaders.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gnc::models::AtmosphereTable t;
  if (!gnc::fuzz::load_csv(data, size, gnc::models::parse_atmosphere_csv, t)) return 0;
  gnc::fuzz::check(t.altitudes().size() == t.densities().size() && t.altitudes().size() == t.sound_speeds().size(),
                   "atmosphere columns of different lengths");
  for (double h : gnc::fuzz::points_of(t.altitudes())) t.eval(h);
  return 0;
}
