#include "gnc/trajectory_update/online_update.hpp"

#include <cstdio>
#include <cstring>

#include "gnc/entry/planet_model.hpp"
#include "gnc/entry/reference_output.hpp"
#include "gnc/trajectory_update/energy_anchor.hpp"
#include "gnc/trajectory_update/online_update_target.hpp"

namespace gnc::trajectory_update {

namespace {

feedback_law::ThetaOptions theta_options(const OnlineUpdateOptions& o) {
  feedback_law::ThetaOptions t;
  t.realtime.activate_bounds = o.activate_bounds;
  return t;
}

}  // namespace

OnlineUpdate::OnlineUpdate(const feedback_law::Catalog& catalog, const entry::TimeProblem& problem,
                           const entry::TerminalTarget& target, double nominal_mass_kg,
                           const OnlineUpdateOptions& options)
    : catalog_(catalog),
      problem_(problem),
      target_(target),
      nominal_mass_kg_(nominal_mass_kg),
      options_(options),
      g_(problem_, catalog_.layout),
      theta_(catalog_, g_, theta_options(options)) {}

const char* OnlineUpdate::compatible(const feedback_law::Catalog& c, const entry::TimeProblem& pb) {
  if (c.np != entry::kNumParams) return "the catalog does not have the entry problem's 12 parameters";
  if (c.references.empty()) return "the catalog has no reference";
  if (c.layout.nx != pb.nx || c.layout.nu != pb.nu || c.layout.nc != pb.nc || c.layout.n_initial != pb.n_initial ||
      c.layout.n_final != pb.n_final || c.layout.free_duration != pb.free_duration)
    return "the catalog's layout is not the entry problem's";
  if (std::strcmp(entry::problem_planet_model(c.problem), entry::planet_model_name(pb.model().planet)) != 0)
    return "the catalog was prepared on another planet model than the entry problem's (entry/planet_model.hpp)";
  return "";
}

msg::ReferenceTrajectory OnlineUpdate::nominal() const {
  const sensitivity::SensitivityData& d = catalog_.references.front().data;
  msg::ReferenceTrajectory r = entry::reference_from_solution(problem_, catalog_.layout, d.z0, d.p0, 0.0);
  r.valid = true;
  r.source = msg::ReferenceSource::Sensitivity;
  r.reason = "catalog nominal";
  return r;
}

msg::ReferenceTrajectory OnlineUpdate::update(const msg::NavEstimate& nav) {
  Eigen::VectorXd p = entry::parameters_from_estimate(nav, target_, nominal_mass_kg_);
  if (options_.keep_reference_crossrange)  // the reference Theta corrects (same search)
    keep_reference_crossrange(catalog_.dense_p.col(theta_.nearest(p).dense), p);
  const feedback_law::ThetaResult& t = theta_.update(p);  // Theta's result object, reused by every call
  const std::string full_reason = t.reason;
  const double full_tau = t.reference.tau;
  const int full_iterations = t.iterations;
  std::string outcome = t.reason;
  bool partial = false;
  if (!t.valid && options_.partial_steps) {  // towards p_r + a (p - p_r), OnlineUpdateOptions
    const Eigen::VectorXd p_r = catalog_.dense_p.col(t.reference.dense);  // the full step's reference
    const Eigen::VectorXd step = p - p_r;
    for (double a : kPartialStepFractions) {
      const Eigen::VectorXd p_a = p_r + a * step;
      if (!theta_.update(p_a).valid) continue;
      p = p_a;
      partial = true;
      char buf[24];
      std::snprintf(buf, sizeof buf, " at %.1f of the step", a);
      outcome = std::string(t.reason) + buf;
      break;
    }
  }
  last_ = &t;
  msg::ReferenceTrajectory r;
  if (t.valid) r = entry::reference_from_solution(problem_, catalog_.layout, t.z(), p, nav.time_s);
  if (partial) anchor_energy(r, nav.energy_jkg);  // energy_anchor.hpp
  r.valid = t.valid;
  r.source = msg::ReferenceSource::Sensitivity;
  // A rejected update reports the full step's verdict.
  r.reason = t.valid ? verdict_text(outcome, t.reference.tau) : verdict_text(full_reason, full_tau);
  r.iterations = t.valid ? t.iterations : full_iterations;
  return r;
}

}  // namespace gnc::trajectory_update
