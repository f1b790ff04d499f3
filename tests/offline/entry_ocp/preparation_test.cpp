// Algorithm 2 on a small configuration (21 points, 5 arcs, 3 references): catalog structure,
// the sub-problem parameters (5.52), the restriction of the nominal (5.67-5.70), and a result
// that is bit-identical for any number of worker processes.
#include <gtest/gtest.h>

#include "../../flight/entry/entry_model_fixture.hpp"
#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/feedback_law/catalog.hpp"

namespace ge = gnc::entry;
namespace eo = gnc::entry_ocp;

namespace {
eo::PrepareOptions small(int jobs) {
  eo::PrepareOptions o;
  o.grid.points = 21;
  o.grid.arcs = 5;
  o.refine_passes = 1;
  o.references = 3;
  o.tnom_end = 0.5;
  o.jobs = jobs;
  return o;
}
Eigen::VectorXd p0() { return ge::nominal_parameters(gnc::models::EntryState{}, ge::TerminalTarget{}); }
const eo::Preparation& prepared(int jobs) {
  static const eo::Preparation one = eo::prepare(entry_test::time_problem(), p0(), small(1), nullptr);
  static const eo::Preparation two = eo::prepare(entry_test::time_problem(), p0(), small(2), nullptr);
  return jobs == 1 ? one : two;
}
}  // namespace

TEST(EntryPreparation, ReferenceIndicesSpreadOverTnom) {
  const std::vector<double> tau = gnc::sensitivity::equidistant_grid(81);
  const std::vector<int> idx = eo::nominal_reference_indices(tau, 60, 0.8);
  ASSERT_EQ(idx.size(), 60u);
  EXPECT_EQ(idx.front(), 0);
  EXPECT_EQ(idx.back(), 64);
  for (size_t k = 1; k < idx.size(); ++k) EXPECT_GT(idx[k], idx[k - 1]);
  EXPECT_THROW(eo::nominal_reference_indices(tau, 70, 0.8), std::invalid_argument);
}

TEST(EntryPreparation, CatalogIsConsistentAndValid) {
  const eo::Preparation& p = prepared(2);
  const gnc::feedback_law::Catalog& c = p.catalog;
  EXPECT_EQ(gnc::feedback_law::validate(c), "");
  EXPECT_TRUE(c.with_multipliers());
  ASSERT_EQ(c.lp(), 3);
  EXPECT_EQ(c.np, ge::kNumParams);
  EXPECT_EQ(c.references[0].tau, 0.0);
  EXPECT_EQ(c.weights.size(), static_cast<size_t>(ge::kNumParams));
  const gnc::sensitivity::Layout& L = c.layout;
  EXPECT_DOUBLE_EQ(c.nominal_duration, p.nominal.solved.solution.z[L.td()]);
  for (int k = 0; k < c.lp(); ++k) {
    const eo::SubProblem& sp = p.subproblems[k];
    // p0(i) = (0, 0, 0, x*(tau_i), target) (5.52)
    EXPECT_EQ(sp.p0.head(3).norm(), 0.0);
    EXPECT_EQ(sp.p0.tail(3), p0().tail(3));
    EXPECT_DOUBLE_EQ(sp.p0[ge::kHs], c.nominal_x(ge::kXH, sp.grid_index));
    EXPECT_EQ(c.references[k].data.p0, sp.p0);
    // The sub-problem's duration is about the nominal time to go (5.70).
    EXPECT_NEAR(sp.solution.z[L.td()], c.nominal_duration * (1 - sp.tau), 0.03 * c.nominal_duration);
  }
  // The first sub-problem is the nominal problem itself.
  EXPECT_LT((p.subproblems[0].solution.z - p.nominal.solved.solution.z).norm(),
            1e-6 * p.nominal.solved.solution.z.norm());
}

TEST(EntryPreparation, RestrictedStartAtZeroIsTheNominal) {
  const eo::Preparation& p = prepared(2);
  const eo::Solved& n = p.nominal.solved;
  const Eigen::VectorXd z0 = eo::restricted_start(entry_test::time_problem(), n.nlp.layout(), n.solution.z, p0(), 0.0);
  EXPECT_LT((z0 - n.solution.z).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(EntryPreparation, ResultDoesNotDependOnJobs) {
  const std::vector<std::uint8_t> a = gnc::feedback_law::encode(prepared(1).catalog);
  const std::vector<std::uint8_t> b = gnc::feedback_law::encode(prepared(2).catalog);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);
}
