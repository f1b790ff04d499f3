// Sensitivities with active inequality constraints: the rocket car with a speed limit v <= 0.4
// (a path constraint, active on an arc around mid-course) and with free duration plus a time
// penalty, against finite differences of re-solved NLPs; Algorithm 1 keeps the active path
// constraints on their boundary.
#include <gtest/gtest.h>

#include "gnc/rocket_car/study.hpp"

using namespace gnc;

namespace {

struct SpeedLimited : rocket_car::RocketCar {
  static constexpr int nc = 1;
  template <class T>
  void path(const T* x, const T*, const T*, T* c) const { c[0] = x[1] - 0.4; }  // (5.1e)
};

// Free duration with a Mayer penalty 0.1 t_d^2 (Problem 4.73 with t_d a decision variable).
struct FreeTime : rocket_car::RocketCar {
  FreeTime() { free_duration = true; }
  template <class T>
  T mayer(const T*, const T& td, const T*) const { return 0.1 * td * td; }
};

template <class P>
struct Solved {
  ocp::OcpNlp<P> nlp;
  ocp::NlpSolution sol;
  ocp::SensitivityAnalysis sens;
};

template <class P>
Solved<P> solve(int arcs, const Eigen::VectorXd& p, const ocp::NlpSolution* warm = nullptr) {
  const int lu = 21;
  P pb;
  sensitivity::Layout L = rocket_car::layout(lu, arcs);
  L.nc = pb.nc;
  L.free_duration = pb.free_duration;
  ocp::OcpNlp<P> nlp(pb, L, p);
  nlp.set_start_from_controls(Eigen::MatrixXd::Zero(lu, 1), Eigen::Vector2d(p[2], p[3]), 3.0);
  if (L.free_duration) nlp.set_duration_bounds(0.5, 10.0);
  ocp::NlpSolution s = ocp::solve(nlp, rocket_car::study_solver_options(), warm);
  EXPECT_TRUE(s.success) << s.status_name;
  ocp::SensitivityAnalysis a = ocp::analyse(ocp::kkt_point(nlp, s));
  return Solved<P>{std::move(nlp), std::move(s), std::move(a)};
}

template <class P>
void check_against_resolves(int arcs, const std::vector<int>& params) {
  const Eigen::VectorXd p0 = rocket_car::nominal_parameters();
  const Solved<P> nom = solve<P>(arcs, p0);
  const double h = 1e-5;
  for (int j : params) {
    Eigen::VectorXd pp = p0, pm = p0;
    pp[j] += h;
    pm[j] -= h;
    const Solved<P> a = solve<P>(arcs, pp, &nom.sol), b = solve<P>(arcs, pm, &nom.sol);
    ASSERT_EQ(a.sens.data.active_constraints, nom.sens.data.active_constraints);
    const Eigen::VectorXd fd = (a.sol.z - b.sol.z) / (2 * h);
    const Eigen::VectorXd ex = nom.sens.data.dzdp.col(j);
    EXPECT_LT((fd - ex).norm(), 1e-5 * ex.norm()) << "arcs " << arcs << " parameter " << rocket_car::parameter_name(j);
  }
}

}  // namespace

TEST(PathConstraint, SpeedLimitIsActiveOnAnArc) {
  const Solved<SpeedLimited> s = solve<SpeedLimited>(20, rocket_car::nominal_parameters());
  const int n_active_path = static_cast<int>(s.sens.data.active_constraints.size()) - s.nlp.layout().n_eq();
  EXPECT_GE(n_active_path, 3);
  EXPECT_EQ(s.sens.weakly_active, 0);
  for (int a = s.nlp.layout().n_eq(); a < s.sens.data.na(); ++a) EXPECT_GT(s.sens.data.mu0[a], 1e-6);
}

TEST(PathConstraint, SensitivitiesMatchResolvedProblems) {
  const std::vector<int> params = {rocket_car::kE, rocket_car::kCd, rocket_car::kRf, rocket_car::kTd};
  for (int arcs : {1, 20}) check_against_resolves<SpeedLimited>(arcs, params);
}

TEST(FreeDuration, SensitivitiesMatchResolvedProblems) {
  check_against_resolves<FreeTime>(20, {rocket_car::kE, rocket_car::kCd, rocket_car::kRf});
  const Solved<FreeTime> s = solve<FreeTime>(20, rocket_car::nominal_parameters());
  EXPECT_GT(s.sol.z[s.nlp.layout().td()], 1.0);  // t_d optimised, away from its bounds
  EXPECT_LT(s.sol.z[s.nlp.layout().td()], 9.0);
}

TEST(PathConstraint, AlgorithmOneKeepsTheActivePathConstraintsOnTheBoundary) {
  const Solved<SpeedLimited> s = solve<SpeedLimited>(20, rocket_car::nominal_parameters());
  Eigen::VectorXd p = rocket_car::nominal_parameters();
  p[rocket_car::kCd] += 0.05;
  const sensitivity::RealtimeResult r =
      sensitivity::realtime_update(s.sens.data, s.nlp.transcription(), p, sensitivity::RealtimeOptions{});
  ASSERT_EQ(r.status, sensitivity::RealtimeStatus::Converged) << sensitivity::to_string(r.status);
  Eigen::VectorXd g;
  s.nlp.transcription().evaluate(r.z, p, g);
  for (int m : s.sens.data.active_constraints) EXPECT_NEAR(g[m], 0.0, 1e-6);
}
