#include "gnc/entry_ocp/bound_activation.hpp"

#include <cmath>
#include <string>

namespace gnc::entry_ocp {

sensitivity::BoundActivation bound_activation(const ocp::KktPoint& point, int i, bool upper) {
  const double b = upper ? point.z_upper[i] : point.z_lower[i];
  if (!std::isfinite(b)) throw ocp::SensitivityError("bound activation: variable " + std::to_string(i) + " has no such bound");
  ocp::KktPoint forced = point;
  (upper ? forced.z_U : forced.z_L)[i] = 1.0;  // >= multiplier_tol: analyse counts the bound active
  const ocp::SensitivityAnalysis a = ocp::analyse(forced);
  const sensitivity::SensitivityData& d = a.data;
  const int n_constraints = static_cast<int>(d.active_constraints.size());
  for (std::size_t k = 0; k < d.active_bounds.size(); ++k) {
    if (d.active_bounds[k].variable != i) continue;
    sensitivity::BoundActivation out;
    out.bound = d.active_bounds[k];
    out.direction = d.dzdq.col(n_constraints + static_cast<int>(k));
    out.direction[i] = upper ? 1.0 : -1.0;
    return out;
  }
  throw ocp::SensitivityError("bound activation: variable " + std::to_string(i) + " did not enter the active set");
}

}  // namespace gnc::entry_ocp
