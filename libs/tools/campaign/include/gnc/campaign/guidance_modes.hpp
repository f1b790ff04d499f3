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
//   guidance of scenarios/mpl_nominal.yaml (trajectory_update.mode fixed, fixed_reference design);
// - oracle (opt-in): the bank profile of an optimal-control problem that knows the case's world
//   exactly (libs/offline/oracle, docs/montecarlo.md "Oracle"), flown open loop through the attitude loop
//   (trajectory_update.mode open_loop with the oracle's command schedule). Its solves run before
//   the runs, in worker processes (GuidanceMode::prepare).
// - two_dof_rotating (opt-in): two_dof with the catalog prepared on the rotating planet with J2
//   and Theta's G(z, p) on that model (guidance.trajectory_update.catalog_planet rotating_j2,
//   docs/two_dof.md "The catalog's planet"); two_dof, fixed_reference and hybrid keep the base
//   scenario's catalog_planet (by default the thesis's non-rotating planet).
// Each sensitivity catalog (docs/two_dof.md) is resolved once per campaign, prepared first when
// the cache has none, and every case of the modes that use it reads that one file.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

// What a mode computed for one case before the runs: the wall time it took and a note that
// starts the run's message in cases.csv.
struct CasePreparation {
  double wall_s = 0.0;
  std::string note;
};

struct GuidanceMode {
  std::string name;
  std::function<void(scenario::Scenario&)> configure;
  // Optional per-case work before any run (the oracle's solves): called once with every case's
  // dispersed scenario (before configure), the number of worker processes and a progress stream
  // (may be null); returns one CasePreparation per case, in order. configure then uses it.
  std::function<std::vector<CasePreparation>(const std::vector<scenario::Scenario>& cases, int jobs,
                                             std::ostream* progress)>
      prepare = nullptr;  // none: the mode needs no preparation
};

// Names make_modes knows, in their canonical order.
const std::vector<std::string>& known_mode_names();

// The nominal bank profile: the signed realised bank of the fixed reference's design flight
// (nodes::design_fixed_reference on the base scenario) against time, reversals included.
std::vector<scenario::BankPoint> nominal_bank_schedule(const scenario::Scenario& base);

// The modes named, in the order given; throws std::invalid_argument for an unknown or repeated
// name. Computes the open-loop schedule once when open_loop is asked for, and resolves the
// catalog once (catalog_cache::resolve_catalog on the base scenario; preparation progress to `progress`,
// may be null) when two_dof, fixed_reference or hybrid is, and the rotating one when
// two_dof_rotating is.
std::vector<GuidanceMode> make_modes(const std::vector<std::string>& names, const scenario::Scenario& base,
                                     std::ostream* progress = nullptr);

}  // namespace gnc::campaign
