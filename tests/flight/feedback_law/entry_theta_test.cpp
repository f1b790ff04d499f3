// Theta on a Mars-entry catalog prepared by Algorithm 2 (entry_ocp::prepare on the scenario's
// entry problem, gnc::nodes::make_entry_problem). The catalog is prepared once by the CTest
// fixture `FeedbackLawEntryCatalog` (this executable with --prepare FILE) and read from
// $GNC_FEEDBACK_ENTRY_CATALOG by the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/nominal.hpp"
#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/feedback_law/theta.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/sensitivity/transcription.hpp"

using namespace gnc;
using feedback_law::Catalog;

namespace {

const char* kScenario = GNC_SOURCE_DIR "/scenarios/mpl_nominal.yaml";

struct Entry {
  entry::TimeProblem problem;
  Catalog catalog;
  sensitivity::Transcription<entry::TimeProblem> g;
};

const Entry& entry_catalog() {
  static const Entry e = [] {
    const char* path = std::getenv("GNC_FEEDBACK_ENTRY_CATALOG");
    if (!path) throw std::runtime_error("GNC_FEEDBACK_ENTRY_CATALOG is not set (run through ctest)");
    entry::TimeProblem pb = nodes::make_entry_problem(scenario::load_scenario(kScenario));
    Catalog c = feedback_law::read_catalog_file(path);
    sensitivity::Transcription<entry::TimeProblem> g(pb, c.layout);
    return Entry{pb, std::move(c), std::move(g)};
  }();
  return e;
}

feedback_law::ThetaOptions options(double tolerance) {
  feedback_law::ThetaOptions o;
  o.realtime.tolerance = tolerance;
  o.realtime.max_iterations = 16;  // the Taylor step and at most 15 corrector iterations
  return o;
}

// Table 6.3: expected entry-interface errors of the initial state.
struct EipError {
  int parameter;
  double magnitude;
};
const EipError kTable63[] = {{entry::kHs, 1.2e3},     {entry::kLons, 2.87e-3}, {entry::kLats, 8.63e-4},
                             {entry::kVs, 0.8},       {entry::kGammas, 3.43e-3}, {entry::kChis, 4.32e-3}};

// Further directions for the slope test: aerodynamic and mass perturbations (Table 6.3:
// dL, dD -0.1 to 0.3) and the target.
const EipError kOthers[] = {{entry::kDL, 0.1},  {entry::kDD, 0.1},     {entry::kDM, 5.0},
                            {entry::kHf, 200.0}, {entry::kLonf, 5e-4}, {entry::kLatf, 5e-4}};

double loglog_slope(const std::vector<double>& h, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST(EntryTheta, AtTheUnperturbedNominalReturnsTheNominalSolution) {
  const Entry& e = entry_catalog();
  feedback_law::Theta theta(e.catalog, e.g, options(1e-6));
  const feedback_law::ThetaResult& r = theta.update(e.catalog.references[0].data.p0);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.reference.lower, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.z(), e.catalog.references[0].data.z0);
}

// Measured (docs/feedback_law.md): the Taylor step leaves defects of 5-60 (metres of altitude
// mostly). The fixed-matrix corrector (5.17) contracts them by about 0.3 per iteration and needed
// 16-17 iterations for gamma_s; the Broyden corrector (RealtimeOptions::broyden, the default)
// brings all six Table 6.3 errors, both signs, below 1e-8 within 15 corrector iterations.
TEST(EntryTheta, Table63EntryInterfaceErrorsAreCorrectedBelow1e8) {
  const Entry& e = entry_catalog();
  feedback_law::Theta theta(e.catalog, e.g, options(1e-8));
  for (const EipError& err : kTable63) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::VectorXd p = e.catalog.references[0].data.p0;
      p[err.parameter] += sign * err.magnitude;
      const feedback_law::ThetaResult& r = theta.update(p);
      std::printf("%-8s %+.3g: %s after %d corrector iterations, max |g_a| %.2e\n", entry::parameter_name(err.parameter),
                  sign * err.magnitude, r.reason, r.iterations, r.error);
      ASSERT_TRUE(r.valid) << entry::parameter_name(err.parameter) << " " << sign * err.magnitude << ": " << r.reason;
      EXPECT_LE(r.error, 1e-8);
      EXPECT_LE(r.iterations, 15) << entry::parameter_name(err.parameter);
    }
  }
}

// Along the catalog's own nominal (p = p0(tau) at every T_dense point up to the last reference)
// Theta is valid (tolerance 1e-6, the node's options) except in at most one reference interval:
// on this 8-reference catalog [tau(3), tau(4)] = [0.28, 0.35], where the bank sweeps through zero
// and the start at tau(r) (5.67-5.70) leaves max |g_a| of 190-270 m (docs/feedback_law.md).
TEST(EntryTheta, ValidAlongTheNominalOutsideOneReferenceInterval) {
  const Entry& e = entry_catalog();
  feedback_law::Theta theta(e.catalog, e.g, options(1e-6));
  std::vector<int> failed_intervals;
  int valid = 0, points = 0;
  for (size_t k = 0; k < e.catalog.dense_tau.size() && e.catalog.dense_tau[k] <= e.catalog.references.back().tau; ++k) {
    const feedback_law::ThetaResult& r = theta.update(e.catalog.dense_p.col(static_cast<Eigen::Index>(k)));
    ++points;
    if (r.valid) {
      ++valid;
      EXPECT_LE(r.error, 1e-6);
    } else if (std::find(failed_intervals.begin(), failed_intervals.end(), r.reference.lower) == failed_intervals.end()) {
      failed_intervals.push_back(r.reference.lower);
    }
  }
  std::printf("valid at %d of %d T_dense points up to the last reference\n", valid, points);
  EXPECT_LE(failed_intervals.size(), 1u);
  EXPECT_GE(valid, points - 6);
}

TEST(EntryTheta, ErrorAgainstTheResolvedNlpShrinksQuadraticallyPerParameter) {
  const Entry& e = entry_catalog();
  feedback_law::Theta theta(e.catalog, e.g, options(1e-9));
  const Eigen::VectorXd& p0 = e.catalog.references[0].data.p0;
  const Eigen::VectorXd& z0 = e.catalog.references[0].data.z0;
  std::vector<EipError> all(std::begin(kTable63), std::end(kTable63));
  all.insert(all.end(), std::begin(kOthers), std::end(kOthers));
  for (const EipError& err : all) {
    std::vector<double> h, d;
    for (double f : {0.25, 0.125, 0.0625}) {
      Eigen::VectorXd p = p0;
      p[err.parameter] += f * err.magnitude;
      const feedback_law::ThetaResult& r = theta.update(p);
      ASSERT_TRUE(r.valid) << entry::parameter_name(err.parameter) << " " << f << ": " << r.reason;
      const entry_ocp::Solved s = entry_ocp::solve_warm(e.problem, e.catalog.layout, p, z0);
      ASSERT_TRUE(s.solution.success) << s.solution.status_name;
      // relative to the variable scale: the entries of z mix metres, radians and seconds
      const Eigen::ArrayXd scale = z0.cwiseAbs().array().max(1e-3);
      h.push_back(f);
      d.push_back(((r.z() - s.solution.z).array().abs() / scale).maxCoeff());
    }
    const double slope = loglog_slope(h, d);
    std::printf("%-8s errors %.2e %.2e %.2e, slope %.2f\n", entry::parameter_name(err.parameter), d[0], d[1], d[2], slope);
    EXPECT_NEAR(slope, 2.0, 0.3) << entry::parameter_name(err.parameter);
  }
}

// Bound activation (docs/feedback_law.md): a perturbation whose Taylor step ends above
// v_f <= 450 m/s is corrected with the bound active. Reference: the NLP re-solved by Ipopt at
// the same p, where the bound is active too.
TEST(EntryTheta, TerminalVelocityBoundIsActivatedLikeTheResolvedNlp) {
  const Entry& e = entry_catalog();
  const sensitivity::Layout& L = e.catalog.layout;
  const int vf = L.x(L.lx() - 1, entry::kXV);
  const double vmax = e.problem.config().max_final_velocity;
  // the first reference and smallest step (inside the correction space, docs/feedback_law.md)
  // along an entry-state direction or the speed of the closed-loop failures (+-100 m/s) whose
  // Taylor step ends 2-15 m/s above the bound
  std::vector<EipError> dirs(std::begin(kTable63), std::end(kTable63));
  dirs.push_back({entry::kVs, 100.0});
  dirs.push_back({entry::kDD, 0.04});
  Eigen::VectorXd p;
  int ref = 0;
  for (; ref < e.catalog.lp() && p.size() == 0; ++ref) {
    const sensitivity::SensitivityData& d = e.catalog.references[ref].data;
    ASSERT_EQ(d.activations.size(), 1u);
    ASSERT_EQ(d.activations[0].bound.variable, vf);
    for (double f = 0.05; f <= 1.0 && p.size() == 0; f *= 1.25) {
      for (const EipError& err : dirs) {
        for (double sign : {-1.0, 1.0}) {
          Eigen::VectorXd q = d.p0;
          q[err.parameter] += sign * f * err.magnitude;
          const double v = d.z0[vf] + d.dzdp.row(vf).dot(q - d.p0);
          if (p.size() == 0 && v > vmax + 2.0 && v < vmax + 15.0) p = q;
        }
      }
    }
  }
  const sensitivity::SensitivityData& d = e.catalog.references[ref - 1].data;
  ASSERT_EQ(p.size(), entry::kNumParams) << "no perturbation pushes the Taylor step above the bound";
  feedback_law::ThetaOptions off = options(1e-8);
  off.realtime.activate_bounds = false;
  feedback_law::Theta without(e.catalog, e.g, off);
  const feedback_law::ThetaResult& r0 = without.update(p);
  EXPECT_FALSE(r0.valid);
  EXPECT_EQ(r0.realtime.culprit, vf);
  const Eigen::VectorXd taylor = d.z0 + d.dzdp * (p - d.p0);

  feedback_law::Theta theta(e.catalog, e.g, options(1e-8));
  const feedback_law::ThetaResult& r = theta.update(p);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.realtime.activated, std::vector<int>{vf});
  EXPECT_NEAR(r.z()[vf], vmax, 1e-9);
  const entry_ocp::Solved s = entry_ocp::solve_warm(e.problem, L, p, d.z0);
  ASSERT_TRUE(s.solution.success) << s.solution.status_name;
  EXPECT_NEAR(s.solution.z[vf], vmax, 1e-5);  // the bound is active in the re-solved NLP too
  const Eigen::ArrayXd scale = d.z0.cwiseAbs().array().max(1e-3);
  const double err = ((r.z() - s.solution.z).array().abs() / scale).maxCoeff();
  const double err_taylor = ((taylor - s.solution.z).array().abs() / scale).maxCoeff();
  std::printf("v_f Taylor %.2f m/s: Theta %s after %d iterations, error against the re-solved NLP %.2e (Taylor step %.2e)\n",
              taylor[vf], r.reason, r.iterations, err, err_taylor);
  EXPECT_LT(err, 0.2 * err_taylor);
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--prepare") {
    try {
      const scenario::Scenario s = scenario::load_scenario(kScenario);
      entry_ocp::PrepareOptions o;
      o.references = 8;
      const entry_ocp::Preparation prep =
          entry_ocp::prepare(nodes::make_entry_problem(s), nodes::nominal_entry_parameters(s), o, &std::cerr);
      feedback_law::write_catalog_file(argv[2], prep.catalog);
      std::cout << "wrote " << argv[2] << " in " << prep.wall_s << " s\n";
      return 0;
    } catch (const std::exception& ex) {
      std::cerr << "prepare: " << ex.what() << "\n";
      return 1;
    }
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
