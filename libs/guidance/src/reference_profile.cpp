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
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(ref.energy_jkg[i]) || !std::isfinite(ref.drag_mps2[i]) ||
        !std::isfinite(ref.lod_vertical[i]))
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

ReferenceProfile::ReferenceProfile(const msg::ReferenceTrajectory& ref) {
  const std::size_t n = ref.energy_jkg.size();
  std::vector<double> e(n), d(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {  // reverse: the splines want increasing energy
    e[i] = ref.energy_jkg[n - 1 - i];
    d[i] = ref.drag_mps2[n - 1 - i];
    u[i] = ref.lod_vertical[n - 1 - i];
  }
  drag_ = NaturalSpline(e, d);
  lod_ = NaturalSpline(std::move(e), std::move(u));
}

ReferencePoint ReferenceProfile::at(double energy_jkg) const {
  const SplinePoint d = drag_.eval(energy_jkg);
  ReferencePoint p;
  p.drag_mps2 = d.value;
  p.drag_d1 = d.d1;
  p.drag_d2 = d.d2;
  p.lod_vertical = lod_.eval(energy_jkg).value;
  return p;
}

}  // namespace gnc::guidance
