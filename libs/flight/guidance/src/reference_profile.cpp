#include "gnc/guidance/reference_profile.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace gnc::guidance {

const char* reference_error_text(ReferenceError e) {
  switch (e) {
    case ReferenceError::None: return "accepted";
    case ReferenceError::NotValid: return "reference marked invalid";
    case ReferenceError::TooFewPoints: return "reference has fewer than 4 samples";
    case ReferenceError::SizeMismatch: return "energy_jkg, drag_mps2 and lod_vertical differ in length";
    case ReferenceError::StateSizeMismatch:
      return "altitude_m, velocity_mps, flight_path_rad must be empty or one per sample";
    case ReferenceError::NotFinite: return "reference holds a non-finite sample";
    case ReferenceError::EnergyNotDecreasing: return "energy_jkg is not strictly decreasing";
    case ReferenceError::DragNotPositive: return "drag_mps2 is not positive";
  }
  return "unknown";
}

ReferenceError check_reference(const msg::ReferenceTrajectory& ref) {
  if (!ref.valid) return ReferenceError::NotValid;
  const std::size_t n = ref.energy_jkg.size();
  if (ref.drag_mps2.size() != n || ref.lod_vertical.size() != n) return ReferenceError::SizeMismatch;
  if (n < 4) return ReferenceError::TooFewPoints;
  const bool any_state = !ref.altitude_m.empty() || !ref.velocity_mps.empty() || !ref.flight_path_rad.empty();
  if (any_state && !has_states(ref)) return ReferenceError::StateSizeMismatch;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(ref.energy_jkg[i]) || !std::isfinite(ref.drag_mps2[i]) ||
        !std::isfinite(ref.lod_vertical[i]))
      return ReferenceError::NotFinite;
    if (any_state && !(std::isfinite(ref.altitude_m[i]) && std::isfinite(ref.velocity_mps[i]) &&
                       ref.velocity_mps[i] > 0.0 && std::isfinite(ref.flight_path_rad[i])))
      return ReferenceError::NotFinite;
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(ref.energy_jkg[i] < ref.energy_jkg[i - 1])) return ReferenceError::EnergyNotDecreasing;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(ref.drag_mps2[i] > 0.0)) return ReferenceError::DragNotPositive;
  }
  return ReferenceError::None;
}

bool has_states(const msg::ReferenceTrajectory& ref) {
  const std::size_t n = ref.energy_jkg.size();
  return ref.altitude_m.size() == n && ref.velocity_mps.size() == n && ref.flight_path_rad.size() == n;
}

ReferenceProfile::ReferenceProfile(const msg::ReferenceTrajectory& ref, const GuidanceModel* model,
                                   double altitude_window_m) {
  const std::size_t n = ref.energy_jkg.size();
  std::vector<double> e(n), d(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {  // reverse: the splines want increasing energy
    e[i] = ref.energy_jkg[n - 1 - i];
    d[i] = ref.drag_mps2[n - 1 - i];
    u[i] = ref.lod_vertical[n - 1 - i];
  }
  if (model != nullptr && has_states(ref)) {
    source_ = DerivativeSource::Model;
    std::vector<double> d1(n), d2(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = n - 1 - i;
      const ModelSample s = model_point(*model, ref.altitude_m[k], ref.velocity_mps[k], altitude_window_m);
      DragLawInput in;
      in.drag = d[i];
      in.altitude = ref.altitude_m[k];
      in.velocity = ref.velocity_mps[k];
      in.flight_path = ref.flight_path_rad[k];
      in.mu = model->planet.mu;
      in.radius = model->planet.radius;
      const DragLawTerms t = drag_law_terms(s.point, in);
      d1[i] = t.drag_d1;        // (3.25b)
      d2[i] = t.a + t.b * u[i];  // (3.30)
    }
    drag_d1_ = NaturalSpline(e, std::move(d1));
    drag_d2_ = NaturalSpline(e, std::move(d2));
  }
  drag_ = NaturalSpline(e, d);
  lod_ = NaturalSpline(std::move(e), std::move(u));
}

ReferencePoint ReferenceProfile::at(double energy_jkg) const {
  const SplinePoint d = drag_.eval(energy_jkg);
  ReferencePoint p;
  p.drag_mps2 = d.value;
  if (source_ == DerivativeSource::Model) {
    // Held constant beyond the ends like the drag itself (derivatives zero there).
    const bool inside = energy_jkg > drag_.x_min() && energy_jkg < drag_.x_max();
    p.drag_d1 = inside ? drag_d1_.eval(energy_jkg).value : 0.0;
    p.drag_d2 = inside ? drag_d2_.eval(energy_jkg).value : 0.0;
  } else {
    p.drag_d1 = d.d1;
    p.drag_d2 = d.d2;
  }
  p.lod_vertical = lod_.eval(energy_jkg).value;
  return p;
}

}  // namespace gnc::guidance
