#include "gnc/guidance/blend_gain.hpp"

#include <cmath>

namespace gnc::guidance {

const char* check_blend(const BlendConfig& c) {
  if (!(c.full_fraction > 0.0 && c.full_fraction <= 1.0)) return "blend.full_fraction must be in (0, 1]";
  if (!(c.start_fraction >= 0.0 && c.start_fraction < 1.0)) return "blend.start_fraction must be in [0, 1)";
  return "";
}

BlendRange blend_range(const BlendConfig& c, double peak_drag_mps2) {
  BlendRange r;
  r.full_mps2 = c.full_fraction * peak_drag_mps2;
  r.start_mps2 = c.start_fraction * r.full_mps2;
  return r;
}

double blend_gain(const BlendRange& r, double sensed_drag_mps2) {
  if (!(sensed_drag_mps2 > r.start_mps2)) return 0.0;  // also NaN
  if (sensed_drag_mps2 >= r.full_mps2) return 1.0;
  const double x = (sensed_drag_mps2 - r.start_mps2) / (r.full_mps2 - r.start_mps2);
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));  // quintic smoothstep, (6.36) gain s(D)
}

}  // namespace gnc::guidance
