// The trajectory update of mode `sensitivity` (Section 6.4) as the LEON2 guest computes it:
// the same steps as the native trajectory-update node's nodes::SensitivityReference, from the
// same inputs, on portable code only (no scenario: the host sends the problem's parameters,
// wire::UpdateSetup):
//  - nominal(): the catalog's nominal optimal trajectory (its reference at tau = 0, solved at
//    p0), valid, reason "catalog nominal";
//  - update(nav): p = entry::parameters_from_estimate(nav, target, m0) with the target moved
//    by keep_reference_crossrange if enabled (options below), Theta(p) with the
//    default options (Algorithm 3; partial steps below), and for a valid result the adapted trajectory
//    (entry::reference_from_solution, times from nav.time_s on); an invalid result carries
//    no samples. reason is the verdict text: Theta's outcome and the normalised time tau of the
//    nearest reference, "iteration limit (tau 0.3120)" (update_verdict.hpp).
// source is Sensitivity; seq, computed_tick and valid_from_tick are left to the caller. The
// native node (nodes::SensitivityReference) runs this same class.
#pragma once

#include <string>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry/time_problem.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/feedback_law/theta.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/sensitivity/transcription.hpp"
#include "gnc/trajectory_update/update_verdict.hpp"

namespace gnc::trajectory_update {

// The lateral target and the bound activation (docs/two_dof.md): with the capped tracker and
// reversals through lift-up, on Monte Carlo cases 100-299 both on lower the two_dof mean miss 26.1 ->
// 22.8 km (p95 73.3 -> 71.4, chute q > 550 Pa in 142 -> 121 runs, 2.19 -> 3.77 updates accepted
// per run); either alone does less (cases 0-99: lateral target 28.2, activation 30.6, both
// 27.3 km, neither 31.8).
//
// Partial steps (a decision beyond Algorithm 3; docs/two_dof.md): when Theta rejects
// the step from the nearest reference's parameter p_r to p, it is tried again towards
// p_r + a (p - p_r) for a = 0.8, 0.6, 0.4, 0.2 in turn, and the first valid result is published
// (reason "OUTCOME at A of the step (tau X)"), its energy axis re-anchored at the estimate's
// energy (energy_anchor.hpp). The tracker then flies a trajectory corrected part of the way
// instead of keeping an older one; the next update starts again from the full p. Monte Carlo,
// 2000 cases, two_dof, mean / p95 miss: 19.3 / 71.0 km without, 16.7 / 64.0 with partial steps
// alone, 13.8 / 47.4 with the re-anchoring (docs/results/two_dof.md, 2026-12-20).
// Scenario keys guidance.trajectory_update.sensitivity.* (nodes::online_update_options).
struct OnlineUpdateOptions {
  bool keep_reference_crossrange = true;  // online_update_target.hpp: Theta corrects range only
  bool activate_bounds = true;             // RealtimeOptions::activate_bounds (v_f <= 450 active)
  bool partial_steps = true;               // above
};

// The fractions a of the partial steps, largest first.
inline constexpr double kPartialStepFractions[] = {0.8, 0.6, 0.4, 0.2};

class OnlineUpdate {
 public:
  // catalog must outlive the OnlineUpdate and be one of the entry problem (compatible()).
  OnlineUpdate(const feedback_law::Catalog& catalog, const entry::TimeProblem& problem,
               const entry::TerminalTarget& target, double nominal_mass_kg,
               const OnlineUpdateOptions& options = {});
  OnlineUpdate(const OnlineUpdate&) = delete;
  OnlineUpdate& operator=(const OnlineUpdate&) = delete;

  // Empty when the catalog fits the problem (parameter count, layout, at least one
  // reference); else what does not fit.
  static const char* compatible(const feedback_law::Catalog& catalog, const entry::TimeProblem& problem);

  msg::ReferenceTrajectory nominal() const;
  msg::ReferenceTrajectory update(const msg::NavEstimate& nav);
  // The result of the last Theta call (with partial steps, the last fraction tried).
  const feedback_law::ThetaResult* last() const { return last_; }

 private:
  const feedback_law::Catalog& catalog_;
  entry::TimeProblem problem_;
  entry::TerminalTarget target_;
  double nominal_mass_kg_;
  OnlineUpdateOptions options_;
  sensitivity::Transcription<entry::TimeProblem> g_;
  feedback_law::Theta theta_;  // refers to catalog_ and g_
  const feedback_law::ThetaResult* last_ = nullptr;
};

}  // namespace gnc::trajectory_update
