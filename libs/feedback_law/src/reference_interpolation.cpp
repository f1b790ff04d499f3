#include "gnc/feedback_law/reference_interpolation.hpp"

namespace gnc::feedback_law {

bool same_active_set(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b) {
  if (a.active_constraints != b.active_constraints || a.active_bounds.size() != b.active_bounds.size()) return false;
  for (std::size_t i = 0; i < a.active_bounds.size(); ++i)
    if (a.active_bounds[i].variable != b.active_bounds[i].variable || a.active_bounds[i].upper != b.active_bounds[i].upper)
      return false;
  return true;
}

namespace {

template <class M>
void lerp(const M& a, const M& b, double s, M& out) {
  out.resize(a.rows(), a.cols());
  out = (1.0 - s) * a + s * b;  // (5.76)
}

}  // namespace

void interpolate_reference(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b, double s,
                           sensitivity::SensitivityData& out) {
  lerp(a.z0, b.z0, s, out.z0);
  lerp(a.p0, b.p0, s, out.p0);
  lerp(a.dzdp, b.dzdp, s, out.dzdp);
  lerp(a.dzdq, b.dzdq, s, out.dzdq);
  lerp(a.mu0, b.mu0, s, out.mu0);
  lerp(a.dmudp, b.dmudp, s, out.dmudp);
  lerp(a.dmudq, b.dmudq, s, out.dmudq);
  out.active_constraints = a.active_constraints;
  out.active_bounds = a.active_bounds;
  out.n_eq = a.n_eq;
  out.z_lower = a.z_lower;
  out.z_upper = a.z_upper;
  out.n_controls = a.n_controls;
  out.nx = a.nx;
  out.defects_per_state = a.defects_per_state;
}

}  // namespace gnc::feedback_law
