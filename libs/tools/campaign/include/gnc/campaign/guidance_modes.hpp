// The guidance modes a campaign compares, each a way to configure a dispersed case:
// - two_dof: the two-degree-of-freedom guidance (Section 6.4): sensitivity-based trajectory
//   updates at 0.1 Hz and drag tracking with the (6.36) blend (trajectory_update.mode sensitivity);
// - fixed_reference: drag tracking of the fixed nominal optimal trajectory, the catalog's nominal,
//   without updates (trajectory_update.mode fixed, fixed_reference catalog);
// - open_loop: the nominal bank profile flown open loop (trajectory_update.mode open_loop with
//   the schedule of nominal_bank_schedule, the same for every case);
// - predictor_corrector: the numeric predictor-corrector of Section 3.2.2 (docs/predictor_corrector.md):
//   the bank profile re-planned every period on the on-board model with the EKF factors and
//   flown directly: the plan's vertical L/D u_ref(E) with the tracker's reversal logic, its
//   drag feedback never engaged (trajectory_update.mode predictor_corrector, its
//   predictor_corrector keys from the base scenario, tracking.drag_feedback false);
// - hybrid: Theta's full step when it converges, else the predictor-corrector's plan of the same
//   slot (trajectory_update.mode sensitivity with sensitivity.partial_steps false and
//   sensitivity.predictor_corrector_fallback true), flown directly like predictor_corrector's
//   plans (tracking.drag_feedback false; docs/two_dof.md, "Predictor-corrector fallback");
// - fixed_design (opt-in, not in the default --modes): drag tracking of the classical reference
//   designed on the truth model (rotation and J2, docs/reference_design.md) without updates, the
//   guidance of scenarios/mpl_nominal.yaml (trajectory_update.mode fixed, fixed_reference design).
// The sensitivity catalog (docs/two_dof.md) is resolved once per campaign, prepared first when
// the cache has none, and every case of both catalog modes reads that one file.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

struct GuidanceMode {
  std::string name;
  std::function<void(scenario::Scenario&)> configure;
};

// Names make_modes knows, in their canonical order.
const std::vector<std::string>& known_mode_names();

// The nominal bank profile: the signed realised bank of the fixed reference's design flight
// (nodes::design_fixed_reference on the base scenario) against time, reversals included.
std::vector<scenario::BankPoint> nominal_bank_schedule(const scenario::Scenario& base);

// The modes named, in the order given; throws std::invalid_argument for an unknown or repeated
// name. Computes the open-loop schedule once when open_loop is asked for, and resolves the
// catalog once (catalog_cache::resolve_catalog on the base scenario; preparation progress to `progress`,
// may be null) when two_dof, fixed_reference or hybrid is.
std::vector<GuidanceMode> make_modes(const std::vector<std::string>& names, const scenario::Scenario& base,
                                     std::ostream* progress = nullptr);

}  // namespace gnc::campaign
