// A small synthetic catalog (consistent sizes, arbitrary values) for the format tests.
#pragma once

#include <limits>

#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law::test {

inline Catalog small_catalog(bool multipliers = true) {
  Catalog c;
  c.problem = "test/small";
  c.metadata = "grid: 5\nnote: synthetic\n";
  c.layout.nx = 2;
  c.layout.nu = 1;
  c.layout.nc = 1;
  c.layout.n_initial = 2;
  c.layout.n_final = 1;
  c.layout.free_duration = true;
  c.layout.tau = sensitivity::equidistant_grid(5);
  c.layout.nodes = sensitivity::shooting_nodes(5, 2);
  c.np = 3;
  c.nominal_duration = 100.0;
  c.weights = {0.5, 0.25, 1.0 / 3.0};
  c.dense_tau = {0.0, 0.1, 0.2, 0.3, 0.4};
  c.dense_p.resize(3, 5);
  for (int k = 0; k < 5; ++k) c.dense_p.col(k) << 1.0, 2.0 - 0.1 * k, -3.0 * k;
  const int nz = c.nz();
  for (int i = 0; i < 2; ++i) {
    Reference r;
    r.tau = c.dense_tau[2 * i];
    r.time = r.tau * c.nominal_duration;
    sensitivity::SensitivityData& d = r.data;
    d.active_constraints = {0, 1, 2, 3, 4, 5, 6, 7 + i};
    d.active_bounds = {{1, true, 0.5}, {2, false, -1.25}};
    const int na = d.na();
    d.z0 = Eigen::VectorXd::LinSpaced(nz, 0.1 * (i + 1), 7.0);
    d.p0 = c.dense_p.col(2 * i);
    d.dzdp = Eigen::MatrixXd::Constant(nz, 3, 1.0 / 3.0) * (i + 1);
    d.dzdq = Eigen::MatrixXd::Identity(nz, na) * -0.7;
    d.z_offset = d.z0 - d.dzdp * d.p0;
    if (multipliers) {
      d.mu0 = Eigen::VectorXd::Constant(na, 1e-300);
      d.dmudp = Eigen::MatrixXd::Constant(na, 3, -2.5e7);
      d.dmudq = Eigen::MatrixXd::Identity(na, na) * std::numeric_limits<double>::denorm_min();
    }
    d.n_eq = c.layout.n_eq();
    d.z_lower = Eigen::VectorXd::Constant(nz, -std::numeric_limits<double>::infinity());
    d.z_upper = Eigen::VectorXd::Constant(nz, std::numeric_limits<double>::infinity());
    d.z_upper[1] = 0.5;
    d.z_upper[4] = 3.5 + i;  // an inactive bound with activation data (format version 2)
    sensitivity::BoundActivation a;
    a.bound = {4, true, d.z_upper[4]};
    a.direction = Eigen::VectorXd::LinSpaced(nz, -0.3, 1.7 + i);
    a.direction[4] = 1.0;
    d.activations.push_back(a);
    d.n_controls = c.layout.n_controls();
    d.nx = c.layout.nx;
    d.defects_per_state = c.layout.arcs();
    c.references.push_back(r);
  }
  c.nominal_tau = {0.0, 0.5, 1.0};
  c.nominal_u.resize(1, 3);
  c.nominal_u << 1.0, -0.0, 3.5;
  c.nominal_x.resize(2, 3);
  c.nominal_x << 0.0, 0.5, 1.0, 0.0, 0.75, 0.0;
  return c;
}

}  // namespace gnc::feedback_law::test
