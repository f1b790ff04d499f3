// Real-time solution approximation, thesis Algorithm 1: the Taylor step (5.13b) followed by
// the feasibility corrector (5.17), with the abort criteria of Section 5.5.3 and the
// control-bound heuristic of Remark 5.30. Portable: std + Eigen, no exceptions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gnc/sensitivity/constraint_function.hpp"
#include "gnc/sensitivity/sensitivity_data.hpp"

namespace gnc::sensitivity {

struct RealtimeOptions {
  double tolerance = 1e-6;        // eps_inf of Algorithm 1, on max |g_a|
  int max_iterations = 15;        // iterates z[1..max_iterations] (criterion 1)
  bool check_contraction = true;  // relaxed contraction (5.28) (criterion 3)
  double contraction_factor = 0.5;// r in ]0, 1[: stop when r |g_a[k+1]| >= |g_a[k]|
  bool check_defects = true;      // stop when all per-state defect norms grew (5.29) (criterion 4)
  bool clamp_control_bounds = true;  // Remark 5.30 for newly violated control bounds
  // A newly violated bound that the data can activate (SensitivityData::activations) is made
  // active instead of ending the corrector (docs/feedback_law.md "Bound activation").
  bool activate_bounds = true;
  bool stop_on_deactivation = true;  // multiplier of an active inequality turned negative
  double activity_tolerance = 1e-9;  // an inactive inequality counts as violated above this
  // Corrector matrix: false = dz/dq of the reference throughout, the fixed-matrix iteration (5.17);
  // true = dz/dq with rank-one ("bad") Broyden updates from the observed steps and constraint
  // changes (docs/feedback_law.md, "Broyden corrector"). The updates stay in the range of dz/dq,
  // so the corrections remain combinations of the optimal sensitivity directions; only the
  // step lengths adapt to the nonlinearity. Feasibility is tested exactly as with (5.17).
  bool broyden = true;
};

enum class RealtimeStatus {
  Converged,            // max |g_a| <= tolerance
  IterationLimit,       // criterion 1
  ActiveSetChanged,     // criterion 2: an inactive constraint/bound became violated
  Deactivated,          // criterion 2: an active inequality's multiplier estimate became < 0
  ContractionViolated,  // criterion 3 (5.28)
  DefectsDiverged,      // criterion 4 (5.29)
  BadInput              // dimensions of data, p or g do not match
};

const char* to_string(RealtimeStatus s);

struct RealtimeIterate {
  int k = 0;                     // 1 = Taylor step, k+1 = after k corrector steps
  double error = 0.0;            // max |g_a(z[k], p)|
  Eigen::VectorXd defect_norms;  // 2-norm of the defects of each state (5.29)
};

struct RealtimeResult {
  RealtimeStatus status = RealtimeStatus::BadInput;
  Eigen::VectorXd z;             // last iterate (the returned approximation)
  Eigen::VectorXd mu;            // multiplier estimate (5.18f)
  std::vector<RealtimeIterate> history;
  int culprit = -1;              // constraint index m (ActiveSetChanged on g, Deactivated) or
                                 // variable index (ActiveSetChanged on a bound), else -1
  bool culprit_is_variable = false;  // culprit is a variable index (a bound), not a constraint
  std::vector<int> clamped;      // controls fixed on their bound (Remark 5.30)
  std::vector<int> activated;    // variables whose bound was activated (SensitivityData::activations)
};

// Runs Algorithm 1 for parameter p. The Taylor step is taken as z0 + dz/dp (p - p0), equal to
// z_offset + dz/dp p of (5.13b) but free of the cancellation in z_offset for large |p|, and
// exact (bit for bit) at p = p0. The multiplier data (mu0, dmudp, dmudq) may be empty: then no
// multiplier estimate is formed and the deactivation criterion is skipped.
RealtimeResult realtime_update(const SensitivityData& data, const ConstraintFunction& g,
                               const Eigen::VectorXd& p, const RealtimeOptions& options);

// Optional instrumentation (thesis Table 6.6): a monotonic clock in seconds, injectable so
// that a target without std::chrono can pass its own timer.
struct RealtimeClock {
  double (*now)(void* context) = nullptr;  // nullptr: no timing
  void* context = nullptr;
  double operator()() const { return now ? now(context) : 0.0; }
};

struct RealtimeTimings {  // seconds, accumulated over one call
  double p_step = 0.0;       // Taylor step (5.13b) incl. the multiplier estimate (5.12)
  double q_step = 0.0;       // corrector steps (5.17), (5.18f)
  double constraints = 0.0;  // evaluations of G(z, p) and of g_a, defect norms, checks
};

// Scratch storage reused between calls (no heap allocation after the first call of a size).
struct RealtimeWorkspace {
  Eigen::VectorXd g, ga, dp, dz, prev_defects, prev_ga;
  Eigen::MatrixXd bu, by;  // Broyden pairs: columns u_i (nz) and y_i / (y_i^T y_i) (na)
  Eigen::VectorXd ga_sum, dmu;  // sum of the steps' g_a and dmu/dq times it (5.18f, formed once)
  std::vector<char> bound_active, fixed, constraint_active, inequality_row;
  std::vector<int> inequality_rows;  // active-set rows of inequalities (deactivation criterion)
  std::vector<int> activations;  // indices into SensitivityData::activations made active
};

// In-place variant: fills `result` (its storage is reused) and, if given, `timings`.
void realtime_update(const SensitivityData& data, const ConstraintFunction& g, const Eigen::VectorXd& p,
                     const RealtimeOptions& options, RealtimeResult& result, RealtimeWorkspace& workspace,
                     RealtimeTimings* timings = nullptr, RealtimeClock clock = {});

// Active constraint values g_a(z, p) for a full constraint vector g, in active-set order.
Eigen::VectorXd active_values(const SensitivityData& data, const Eigen::VectorXd& z,
                              const Eigen::VectorXd& g);

// Per-state 2-norms of the defects in g (5.29).
Eigen::VectorXd defect_norms(const SensitivityData& data, const Eigen::VectorXd& g);

}  // namespace gnc::sensitivity
