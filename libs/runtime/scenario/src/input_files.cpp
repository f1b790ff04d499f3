#include "input_files.hpp"

#include <cmath>
#include <stdexcept>

#include "gnc/input_file/input_file.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/scenario/derived.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario::detail {
namespace {

std::string num(double v) { return format_number(v); }

// Runs a table reader, reporting its error at the key.
template <class F>
auto read_table(const Context& ctx, const std::string& key, F read) {
  try {
    return read();
  } catch (const std::runtime_error& e) {
    ctx.fail_key(key, e.what());
  }
}

// The altitudes the flight crosses: from the altitude floor up to the (perturbed) entry.
void check_altitudes(const Context& ctx, const std::string& key, const std::string& path, double lo, double hi,
                     const Scenario& s) {
  const double floor = s.stop.altitude_floor_m, entry = perturbed_entry(s).altitude_m;
  if (lo > floor || hi < entry)
    ctx.fail_key(key, path + ": column altitude_m covers " + num(lo) + " .. " + num(hi) +
                          " m, the flight needs " + num(floor) + " m (stop.altitude_floor_m) .. " + num(entry) +
                          " m (entry)");
}

}  // namespace

void check_input_files(const Context& ctx, const Scenario& s) {
  const models::AtmosphereTable atmosphere =
      s.atmosphere.table == "builtin"
          ? models::make_atmosphere(models::AtmosphereVariant::Nominal)
          : read_table(ctx, "atmosphere.table", [&] { return models::load_atmosphere_csv(s.atmosphere.table); });
  if (s.atmosphere.table != "builtin")
    check_altitudes(ctx, "atmosphere.table", s.atmosphere.table, atmosphere.altitudes().front(),
                    atmosphere.altitudes().back(), s);
  if (s.aerodynamics.table != "builtin") {
    const models::AeroTable aero =
        read_table(ctx, "aerodynamics.table", [&] { return models::load_aero_csv(s.aerodynamics.table); });
    // The Mach numbers of the flight: from the target's to the (perturbed) entry's, with the
    // speed of sound of the scenario's atmosphere.
    const Entry e = perturbed_entry(s);
    const double low = s.target.velocity_mps / atmosphere.sound_speed(s.target.altitude_m);
    const double high = e.velocity_mps / atmosphere.sound_speed(e.altitude_m);
    const double lo = aero.machs().front(), hi = aero.machs().back();
    if (lo > low || hi < high)
      ctx.fail_key("aerodynamics.table", s.aerodynamics.table + ": column mach covers " + num(lo) + " .. " + num(hi) +
                                             ", the flight needs " + num(std::floor(low * 100) / 100) + " (target) .. " +
                                             num(std::ceil(high * 100) / 100) + " (entry)");
  }
  if (s.wind.model == WindModel::Table) {
    const models::TableRows w = read_table(ctx, "wind.table", [&] { return models::load_wind_csv(s.wind.table); });
    check_altitudes(ctx, "wind.table", s.wind.table, w.columns[0].front(), w.columns[0].back(), s);
  }
  if (uses_catalog(s.guidance.trajectory_update) && s.guidance.trajectory_update.catalog != "auto") {
    try {
      input_file::File(s.guidance.trajectory_update.catalog, input_file::Kind::Catalog);
    } catch (const input_file::Error& e) {
      ctx.fail_key("guidance.trajectory_update.catalog", e.what());
    }
  }
}

}  // namespace gnc::scenario::detail
