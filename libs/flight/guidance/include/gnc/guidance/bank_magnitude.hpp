// Bank-angle magnitude from a commanded vertical lift-over-drag (3.41) with saturation
// (3.42-3.43). The magnitude is limited to [bank_min, bank_max] (the margin s of Section
// 3.1.4, so that a lateral lift component, hence crossrange control, always remains):
//   cos|sigma| = clamp(u_cmd / (L/D), cos(bank_max), cos(bank_min)).
#pragma once

namespace gnc::guidance {

struct BankMagnitude {
  double bank_rad = 0.0;      // |sigma| in [bank_min, bank_max]
  double lod_vertical = 0.0;  // (L/D) cos|sigma|, the vertical L/D actually commanded
  int saturation = 0;         // +1: lift-up limit reached, -1: lift-down limit, 0: inside
};

// lod_model: the model lift-over-drag ratio; 0 <= bank_min < bank_max <= pi. Without lift
// authority (lod_model <= 0 or a non-finite ratio) the magnitude is 90 deg (within the limits).
BankMagnitude bank_magnitude(double u_cmd, double lod_model, double bank_min_rad, double bank_max_rad);

}  // namespace gnc::guidance
