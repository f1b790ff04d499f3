#include "gnc/trajectory_update/update_trigger.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::trajectory_update {

namespace {

// y at energy e on samples of decreasing energy, linear, held beyond the ends.
double at_energy(const std::vector<double>& energy, const std::vector<double>& y, double e) {
  const std::size_t n = energy.size();
  if (e >= energy.front()) return y.front();
  if (e <= energy.back()) return y.back();
  std::size_t lo = 0, hi = n - 1;  // energy[lo] > e > energy[hi]
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (energy[mid] > e ? lo : hi) = mid;
  }
  const double w = (energy[lo] - e) / (energy[lo] - energy[hi]);
  return y[lo] + w * (y[hi] - y[lo]);
}

}  // namespace

void UpdateTrigger::track(const msg::ReferenceTrajectory& ref) {
  ref_ = ref;
  tracking_ = ref.energy_jkg.size() >= 2 && ref.longitude_rad.size() == ref.energy_jkg.size() &&
              ref.latitude_rad.size() == ref.energy_jkg.size() && ref.drag_mps2.size() == ref.energy_jkg.size();
  have_previous_ = false;
  error_integral_ = ref_integral_ = 0.0;
  errors_ = TrackingErrors{};
}

void UpdateTrigger::observe(const msg::NavEstimate& nav) {
  if (!tracking_ || nav.tick < ref_.valid_from_tick) return;
  const double e = nav.energy_jkg;
  const double lon = at_energy(ref_.energy_jkg, ref_.longitude_rad, e);
  const double lat = at_energy(ref_.energy_jkg, ref_.latitude_rad, e);
  errors_.position_km = guidance::central_angle(lon, lat, nav.longitude_rad, nav.latitude_rad) * models::kMarsRadius * 1e-3;
  const double d_ref = at_energy(ref_.energy_jkg, ref_.drag_mps2, e);
  const double err = nav.drag_mps2 - d_ref;
  if (have_previous_) {
    const double de = previous_energy_ - e;  // > 0 along the flight
    error_integral_ += 0.5 * (err + previous_error_) * de;
    ref_integral_ += 0.5 * (d_ref + previous_ref_) * de;
  }
  have_previous_ = true;
  previous_energy_ = e;
  previous_error_ = err;
  previous_ref_ = d_ref;
  errors_.drag_fraction = ref_integral_ > 0.0 ? std::fabs(error_integral_) / ref_integral_ : 0.0;
}

bool UpdateTrigger::needs_update() const {
  return errors_.position_km > cfg_.position_error_km || errors_.drag_fraction > cfg_.drag_error_fraction;
}

}  // namespace gnc::trajectory_update
