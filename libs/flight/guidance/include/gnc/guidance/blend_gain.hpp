// The gain s(D) of the two-degree-of-freedom blend (6.36),
//   u_com = u_ref + s(D) (l - u_ref) + o,   l = (-a + D''_ref)/b,  o = nu/b   (6.35),
// scheduled on the sensed drag D: close to zero in the low-drag hypersonic phase (the command
// is the reference's vertical L/D), one from half the expected peak drag on (the full
// feedback linearisation). Section 6.4 asks for "a smooth sigmoid, scaled such that the gain
// reaches one at 50 % of the expected maximal acceleration"; the project's sigmoid is the
// quintic smoothstep (C2: value, slope and curvature continuous at both ends)
//   x = (D - D_0) / (D_1 - D_0) clamped to [0, 1],   s = x^3 (10 - 15 x + 6 x^2),
// with D_1 = full_fraction * D_peak (D_peak: the largest drag of the tracked reference) and
// D_0 = start_fraction * D_1 (docs/two_dof.md).
#pragma once

namespace gnc::guidance {

struct BlendConfig {
  double full_fraction = 0.5;   // D_1 / D_peak: where s reaches one (Section 6.4: 50 %)
  double start_fraction = 0.0;  // D_0 / D_1: where s leaves zero, in [0, 1)
};

// Empty string if usable, else the name of the bad field.
const char* check_blend(const BlendConfig& c);

// The drags D_0 and D_1 of the sigmoid for a reference whose peak drag is peak_drag_mps2.
struct BlendRange {
  double start_mps2 = 0.0;  // D_0
  double full_mps2 = 0.0;   // D_1
};
BlendRange blend_range(const BlendConfig& c, double peak_drag_mps2);

// s(D) in [0, 1]; 0 for D <= D_0 (and for a non-finite D), 1 for D >= D_1.
double blend_gain(const BlendRange& r, double sensed_drag_mps2);

}  // namespace gnc::guidance
