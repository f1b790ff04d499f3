// Collects the KktPoint of an OcpNlp at an Ipopt solution.
#pragma once

#include "gnc/ocp/ipopt_solver.hpp"
#include "gnc/ocp/ocp_nlp.hpp"
#include "gnc/ocp/sensitivity_analysis.hpp"

namespace gnc::ocp {

template <class Problem>
KktPoint kkt_point(const OcpNlp<Problem>& nlp, const NlpSolution& s) {
  KktPoint k;
  FirstOrder fo;
  nlp.derivatives().first_order(s.z, nlp.parameters(), fo);
  k.z = s.z;
  k.p = nlp.parameters();
  k.g = fo.g;
  k.grad_f = fo.grad_f;
  k.jac = fo.jac;
  k.lambda = s.lambda;
  k.z_L = s.z_L;
  k.z_U = s.z_U;
  k.z_lower = nlp.lower();
  k.z_upper = nlp.upper();
  const TranscriptionDerivatives<Problem> d = nlp.derivatives();
  const Eigen::VectorXd z = s.z, p = nlp.parameters();
  k.hessian = [d, z, p](const Eigen::VectorXd& lambda) { return d.hessian(z, p, 1.0, lambda); };
  const sensitivity::Layout& L = nlp.layout();
  k.n_eq = L.n_eq();
  k.n_controls = L.n_controls();
  k.nx = L.nx;
  k.defects_per_state = L.arcs();
  return k;
}

}  // namespace gnc::ocp
