#include "gnc/entry_ocp/entry_nlp.hpp"

#include <stdexcept>

namespace gnc::entry_ocp {

Method parse_method(const std::string& n) {
  if (n == "multiple-shooting") return Method::MultipleShooting;
  if (n == "single-shooting") return Method::SingleShooting;
  if (n == "full-discretisation") return Method::FullDiscretisation;
  throw std::invalid_argument("transcription method '" + n +
                              "': expected multiple-shooting, single-shooting or full-discretisation");
}

const char* method_name(Method m) {
  switch (m) {
    case Method::MultipleShooting: return "multiple-shooting";
    case Method::SingleShooting: return "single-shooting";
    case Method::FullDiscretisation: return "full-discretisation";
  }
  return "?";
}

sensitivity::Layout make_layout(const std::vector<double>& tau, Method method, int arcs) {
  sensitivity::Layout L;
  L.nx = entry::kNumStates;
  L.nu = 1;
  L.nc = entry::kNumPath;
  L.n_initial = 6;
  L.n_final = 3;
  L.free_duration = true;
  L.tau = tau;
  const int lu = static_cast<int>(tau.size());
  const int a = method == Method::SingleShooting ? 1 : method == Method::FullDiscretisation ? lu - 1 : arcs;
  if (a < 1 || a > lu - 1) throw std::invalid_argument("grid: arcs must lie in [1, points - 1]");
  L.nodes = sensitivity::shooting_nodes(lu, a);
  const std::string e = L.validate();
  if (!e.empty()) throw std::invalid_argument(e);
  return L;
}

EntryNlp make_nlp(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& p) {
  EntryNlp nlp(pb, L, p);
  nlp.set_control_bounds(0, -kMaxBankRate, kMaxBankRate);
  nlp.set_state_bounds(entry::kXSigma, -kBankStateBound, kBankStateBound);
  const int last = L.lx() - 1;
  nlp.set_bound(L.x(last, entry::kXV), -EntryNlp::kInf, pb.config().max_final_velocity);  // (6.16d)
  nlp.set_duration_bounds(kMinDuration, kMaxDuration);
  return nlp;
}

ocp::SolverOptions solver_options() {
  ocp::SolverOptions o;
  o.tol = 1e-10;
  o.constr_viol_tol = 1e-10;
  o.dual_inf_tol = 1e-8;
  o.max_iter = 500;
  o.use_scaling = true;
  o.honor_original_bounds = false;  // an active v_f bound keeps its terminal defect closed (entry_nlp.hpp)
  return o;
}

}  // namespace gnc::entry_ocp
