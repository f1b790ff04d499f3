// The Ipopt adapter: success, named failures, warm start, ipopt.opt not read.
#include "gnc/ocp/ipopt_solver.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "gnc/rocket_car/study.hpp"

using namespace gnc;

namespace {

rocket_car::Nlp nlp(int lu, int arcs, const Eigen::VectorXd& p) {
  rocket_car::Nlp n(rocket_car::RocketCar{}, rocket_car::layout(lu, arcs), p);
  n.set_start_from_controls(Eigen::MatrixXd::Zero(lu, 1), Eigen::Vector2d(p[2], p[3]), p[6]);
  return n;
}

// min (y - 500)^2 s.t. y - x = 0, x <= 450: the solution x = y = 450 has its bound active, as
// the terminal velocity of the entry problem on the rotating planet (v_f <= 450 m/s) has.
class BoundOnALinkedVariable : public ocp::Nlp {
 public:
  int n() const override { return 2; }
  int m() const override { return 1; }
  void bounds(Eigen::VectorXd& z_l, Eigen::VectorXd& z_u, Eigen::VectorXd& g_l, Eigen::VectorXd& g_u) const override {
    z_l = Eigen::Vector2d::Constant(-1e19);
    z_u = Eigen::Vector2d(450.0, 1e19);
    g_l = g_u = Eigen::VectorXd::Zero(1);
  }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(400.0, 400.0); }
  double objective(const Eigen::VectorXd& z) override { return (z[1] - 500.0) * (z[1] - 500.0); }
  void gradient(const Eigen::VectorXd& z, Eigen::VectorXd& grad) override { grad = Eigen::Vector2d(0.0, 2.0 * (z[1] - 500.0)); }
  void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& g) override { g = Eigen::VectorXd::Constant(1, z[1] - z[0]); }
  const ocp::Pattern& jacobian_pattern() const override { return jac_; }
  void jacobian_values(const Eigen::VectorXd&, double* v) override { v[0] = -1.0; v[1] = 1.0; }
  const ocp::Pattern& hessian_pattern() const override { return hess_; }
  void hessian_values(const Eigen::VectorXd&, double sigma, const Eigen::VectorXd&, double* v) override { v[0] = 2.0 * sigma; }
  bool scaling(double&, Eigen::VectorXd&, Eigen::VectorXd&) const override { return false; }

 private:
  ocp::Pattern jac_{{0, 0}, {0, 1}};
  ocp::Pattern hess_{{1, 1}};
};

double equality_residual(const ocp::NlpSolution& s) { return std::abs(s.z[1] - s.z[0]); }

}  // namespace

// Ipopt solves with every bound relaxed by 1e-8 |bound|; projecting the final point back onto
// the bound (honor_original_bounds, Ipopt's default) moves x alone and opens the equality by
// about 450e-8. Without the projection the returned point satisfies the equality to
// constr_viol_tol and the bound to the relaxation.
TEST(IpoptSolver, FinalPointKeepsItsConstraintsWithoutTheBoundProjection) {
  ocp::SolverOptions o;
  BoundOnALinkedVariable nlp;
  const ocp::NlpSolution projected = ocp::solve(nlp, o);
  ASSERT_TRUE(projected.success) << projected.status_name;
  EXPECT_EQ(projected.z[0], 450.0);
  EXPECT_GT(equality_residual(projected), 1e-6);
  o.honor_original_bounds = false;
  const ocp::NlpSolution kept = ocp::solve(nlp, o);
  ASSERT_TRUE(kept.success) << kept.status_name;
  EXPECT_LE(equality_residual(kept), o.constr_viol_tol);
  EXPECT_NEAR(kept.z[0], 450.0, 450.0 * 1e-8);
  EXPECT_NEAR(kept.z[1], 450.0, 450.0 * 1e-8);
}

TEST(IpoptSolver, SolvesTheRocketCar) {
  rocket_car::Nlp n = nlp(21, 20, rocket_car::nominal_parameters());
  const ocp::NlpSolution s = ocp::solve(n, rocket_car::study_solver_options());
  ASSERT_TRUE(s.success) << s.status_name;
  EXPECT_EQ(s.status_name, "Solve_Succeeded");
  Eigen::VectorXd g;
  n.constraints(s.z, g);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(s.iterations, 0);
}

TEST(IpoptSolver, WarmStartNeedsFewerIterations) {
  const Eigen::VectorXd p0 = rocket_car::nominal_parameters();
  rocket_car::Nlp n = nlp(41, 40, p0);
  const ocp::NlpSolution nominal = ocp::solve(n, rocket_car::study_solver_options());
  ASSERT_TRUE(nominal.success);
  Eigen::VectorXd p = p0;
  p[rocket_car::kCd] = 1.05;
  n.set_parameters(p);
  const ocp::NlpSolution cold = ocp::solve(n, rocket_car::study_solver_options());
  const ocp::NlpSolution warm = ocp::solve(n, rocket_car::study_solver_options(), &nominal);
  ASSERT_TRUE(cold.success && warm.success);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LT((warm.z - cold.z).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(IpoptSolver, ReportsNonSuccessByName) {
  rocket_car::Nlp n = nlp(21, 20, rocket_car::nominal_parameters());
  ocp::SolverOptions o = rocket_car::study_solver_options();
  o.max_iter = 1;
  const ocp::NlpSolution s = ocp::solve(n, o);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.status_name, "Maximum_Iterations_Exceeded");
  n.set_control_bounds(0, 0.0, 0.0);  // no thrust: the car cannot move to r_f = 1
  const ocp::NlpSolution inf = ocp::solve(n, rocket_car::study_solver_options());
  EXPECT_FALSE(inf.success);
  EXPECT_NE(inf.status_name, "Solve_Succeeded");
  EXPECT_NE(inf.status_name, "Unknown_Ipopt_Status");
}

TEST(IpoptSolver, EveryStatusHasItsOwnName) {
  std::set<std::string> names;
  const int codes[] = {0, 1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -10, -11, -12, -13, -100, -101, -102, -199};
  for (int c : codes) names.insert(ocp::ipopt_status_name(c));
  EXPECT_EQ(names.size(), sizeof(codes) / sizeof(codes[0]));
  EXPECT_EQ(names.count("Unknown_Ipopt_Status"), 0u);
}

TEST(IpoptSolver, IgnoresIpoptOptInTheWorkingDirectory) {
  std::string dir = (std::filesystem::temp_directory_path() / "gnc_ocp_optXXXXXX").string();
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const char* tmpl = dir.c_str();
  char old[4096];
  ASSERT_NE(getcwd(old, sizeof old), nullptr);
  ASSERT_EQ(chdir(tmpl), 0);
  { std::ofstream(std::string(tmpl) + "/ipopt.opt") << "max_iter 0\n"; }
  rocket_car::Nlp n = nlp(11, 10, rocket_car::nominal_parameters());
  const ocp::NlpSolution s = ocp::solve(n, rocket_car::study_solver_options());
  ASSERT_EQ(chdir(old), 0);
  std::remove((std::string(tmpl) + "/ipopt.opt").c_str());
  rmdir(tmpl);
  EXPECT_TRUE(s.success) << s.status_name;
}

TEST(IpoptSolver, AppendixFScalingGivesTheSameSolution) {
  const Eigen::VectorXd p = rocket_car::nominal_parameters();
  rocket_car::Nlp plain = nlp(31, 30, p), scaled = nlp(31, 30, p);
  Eigen::MatrixXd U(31, 1);
  for (int i = 0; i < 31; ++i) U(i, 0) = 0.8 - 1.6 * i / 30.0;  // a non-zero start for the factors
  const Eigen::Vector2d x0(p[rocket_car::kRs], p[rocket_car::kVs]);
  plain.set_start_from_controls(U, x0, p[rocket_car::kTd]);
  scaled.set_start_from_controls(U, x0, p[rocket_car::kTd]);
  scaled.enable_scaling(1.0);
  double alpha = 0;
  Eigen::VectorXd a, b;
  ASSERT_TRUE(scaled.scaling(alpha, a, b));
  EXPECT_FALSE(plain.scaling(alpha, a, b));
  ocp::SolverOptions o = rocket_car::study_solver_options();
  o.use_scaling = true;
  const ocp::NlpSolution s1 = ocp::solve(plain, o), s2 = ocp::solve(scaled, o);
  ASSERT_TRUE(s1.success && s2.success) << s1.status_name << " " << s2.status_name;
  EXPECT_LT((s1.z - s2.z).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((s1.lambda - s2.lambda).cwiseAbs().maxCoeff(), 1e-8);  // multipliers are unscaled
}
