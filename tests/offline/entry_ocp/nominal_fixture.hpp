// One solved nominal of Problem 6.15 shared by the tests of a test binary (solved once, ~10 s):
// 81 points, 20 arcs, equidistant grid (the properties checked do not depend on refinement).
#pragma once

#include "../../flight/entry/entry_model_fixture.hpp"
#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/nominal.hpp"

namespace entry_test {

inline Eigen::VectorXd p0() {
  return gnc::entry::nominal_parameters(gnc::models::EntryState{}, gnc::entry::TerminalTarget{});
}

inline const gnc::entry_ocp::Solved& nominal() {
  static const gnc::entry_ocp::Solved s = gnc::entry_ocp::solve_cold(
      time_problem(),
      gnc::entry_ocp::make_layout(gnc::sensitivity::equidistant_grid(81), gnc::entry_ocp::Method::MultipleShooting, 20),
      p0());
  return s;
}

}  // namespace entry_test
