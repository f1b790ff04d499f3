#include "gnc/guidance/bank_magnitude.hpp"

#include <cmath>

namespace gnc::guidance {

BankMagnitude bank_magnitude(double u_cmd, double lod_model, double bank_min_rad, double bank_max_rad) {
  const double cos_hi = std::cos(bank_min_rad);  // most lift up allowed
  const double cos_lo = std::cos(bank_max_rad);  // most lift down allowed
  const double ratio = u_cmd / lod_model;         // (D/L) u_com of (3.41)
  BankMagnitude out;
  if (!(lod_model > 0.0) || !std::isfinite(ratio)) {  // no lift authority: lift-neutral
    out.bank_rad = std::fmin(std::fmax(0.5 * 3.14159265358979323846, bank_min_rad), bank_max_rad);
  } else if (ratio >= cos_hi) {  // (3.42), (3.43a) with margin
    out.bank_rad = bank_min_rad;
    out.saturation = 1;
  } else if (ratio <= cos_lo) {  // (3.42), (3.43b) with margin
    out.bank_rad = bank_max_rad;
    out.saturation = -1;
  } else {
    out.bank_rad = std::acos(ratio);  // (3.41)
  }
  out.lod_vertical = lod_model * std::cos(out.bank_rad);
  return out;
}

}  // namespace gnc::guidance
