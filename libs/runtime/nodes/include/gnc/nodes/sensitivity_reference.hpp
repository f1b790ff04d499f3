// The reference trajectories of trajectory-update mode `sensitivity` (Section 6.4): the
// near-optimal feedback law Theta (Algorithm 3, libs/flight/feedback_law) on the scenario's catalog
// and entry problem (entry_problem_factory.hpp). The update itself is the portable
// trajectory_update::OnlineUpdate, the class the LEON2 guest runs; this class adds the checks of
// the catalog against the scenario.
//  - nominal(): the catalog's nominal optimal trajectory (its reference at tau = 0, solved at
//    p0), the reference published at start and the `fixed_reference: catalog` baseline;
//  - update(nav): p from the navigation estimate and the EKF factors (entry::
//    parameters_from_estimate: dL, dD, dm, the estimated state, the target), Theta(p), and the
//    adapted trajectory as drag and vertical L/D against energy (entry::reference_from_solution,
//    times from nav.time_s on). valid carries Theta's verdict (converged and no inactive
//    constraint violated); an invalid result carries no samples, so the tracker keeps its
//    current reference (msg::ReferenceTrajectory); reason is the verdict text
//    (trajectory_update/update_verdict.hpp).
// seq, computed_tick and valid_from_tick are left to the node.
#pragma once

#include <memory>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/trajectory_update/online_update.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

class SensitivityReference {
 public:
  // Throws std::invalid_argument when the catalog does not fit the scenario's problem (number of
  // parameters, layout, or a nominal parameter p0 other than the scenario's entry and target).
  // The online update's options are the scenario's (online_update_options).
  SensitivityReference(const scenario::Scenario& s, std::shared_ptr<const feedback_law::Catalog> catalog);
  SensitivityReference(const SensitivityReference&) = delete;
  SensitivityReference& operator=(const SensitivityReference&) = delete;

  msg::ReferenceTrajectory nominal() const { return update_.nominal(); }
  msg::ReferenceTrajectory update(const msg::NavEstimate& nav) { return update_.update(nav); }

  const feedback_law::Catalog& catalog() const { return *catalog_; }
  // The Theta result of the last update() (nullptr before the first).
  const feedback_law::ThetaResult* last() const { return update_.last(); }

 private:
  std::shared_ptr<const feedback_law::Catalog> catalog_;  // shared read only (shared_catalog.hpp)
  trajectory_update::OnlineUpdate update_;                   // refers to *catalog_
};

}  // namespace gnc::nodes
