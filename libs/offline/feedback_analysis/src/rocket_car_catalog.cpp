#include "gnc/feedback_analysis/rocket_car_catalog.hpp"

#include <cstdio>
#include <stdexcept>

#include "gnc/feedback_law/norm_weights.hpp"
#include "gnc/ocp/validity_limits.hpp"
#include "gnc/rocket_car/study.hpp"

namespace gnc::feedback_analysis {

using namespace gnc::rocket_car;

feedback_law::Catalog rocket_car_catalog(const RocketCarCatalogOptions& o) {
  if (o.references < 1 || o.stride < 1 || (o.references - 1) * o.stride >= o.grid_points - 1)
    throw std::invalid_argument("rocket_car_catalog: references * stride must stay inside the grid");
  const Eigen::VectorXd p0 = nominal_parameters();
  const Nominal nominal = solve(o.grid_points, o.arcs, p0);
  const sensitivity::Layout& L = nominal.nlp.layout();
  const Eigen::MatrixXd X = nominal.nlp.transcription().integrated_states(nominal.solution.z, p0);
  auto p_at = [&](int i) {  // (5.64)
    Eigen::VectorXd p = p0;
    p[kRs] = X(i, 0);
    p[kVs] = X(i, 1);
    p[kTd] = p0[kTd] * (1.0 - L.tau[i]);
    return p;
  };

  feedback_law::Catalog c;
  c.problem = "rocket_car/5.19";
  c.layout = L;
  c.np = kNumParams;
  c.nominal_duration = p0[kTd];
  const int n_dense = o.references * o.stride;
  c.dense_p.resize(c.np, n_dense);
  for (int k = 0; k < n_dense; ++k) {
    c.dense_tau.push_back(L.tau[k]);
    c.dense_p.col(k) = p_at(k);
  }
  std::vector<Eigen::VectorXd> w;
  for (int i = 0; i < o.references; ++i) {
    const int k = i * o.stride;
    Nominal sub = solve(o.grid_points, o.arcs, c.dense_p.col(k));
    feedback_law::Reference r;
    r.tau = L.tau[k];
    r.time = r.tau * c.nominal_duration;
    r.data = sub.sensitivity.data;
    r.data.p0 = c.dense_p.col(k);
    w.push_back(ocp::validity_limits(sub.kkt, sub.sensitivity).weights);  // (5.60)
    c.references.push_back(std::move(r));
  }
  c.weights = feedback_law::mean_normalised_weights(w);  // (5.61)
  if (o.with_nominal) {  // the nominal is the sub-problem at tau = 0 on the same grid
    c.nominal_tau = L.tau;
    c.nominal_u = nominal.nlp.transcription().controls(nominal.solution.z).transpose();
    c.nominal_x = X.transpose();
  }
  char meta[256];
  std::snprintf(meta, sizeof meta, "problem: rocket car (5.19)\ngrid_points: %d\narcs: %d\nreferences: %d\nstride: %d\n",
                o.grid_points, o.arcs, o.references, o.stride);
  c.metadata = meta;
  const std::string problem = feedback_law::validate(c);
  if (!problem.empty()) throw std::logic_error("rocket_car_catalog: " + problem);
  return c;
}

sensitivity::Transcription<RocketCar> rocket_car_constraints(const feedback_law::Catalog& c) {
  return sensitivity::Transcription<RocketCar>(RocketCar{}, c.layout);
}

}  // namespace gnc::feedback_analysis
