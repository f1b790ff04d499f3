// gnc analyze theta-scan's library part on the rocket-car catalog: every reference returns its
// z0 exactly, the dense points are all scanned, the Appendix E names decode the layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "gnc/feedback_analysis/theta_scan.hpp"
#include "../../flight/feedback_law/rocket_car_fixture.hpp"

using namespace gnc;
using feedback_law::Catalog;

TEST(ThetaScan, RocketCarReferencesAreExactAndEveryDensePointIsScanned) {
  const Catalog& c = feedback_law::test::rocket_car();
  const auto g = feedback_analysis::rocket_car_constraints(c);
  feedback_analysis::ThetaScanOptions o;
  o.theta.realtime.tolerance = 1e-10;
  const feedback_analysis::ThetaScan s = feedback_analysis::theta_scan(c, g, o);
  int refs = 0, dense = 0, offsets = 0;
  for (const auto& p : s.points) {
    if (p.kind == "reference") {
      ++refs;
      EXPECT_TRUE(p.valid && p.exact) << "reference " << p.index << ": " << p.reason;
      EXPECT_EQ(p.iterations, 0);
    }
    if (p.kind == "dense") {
      ++dense;
      EXPECT_TRUE(p.valid) << "dense " << p.index << ": " << p.reason << " " << p.culprit;
    }
    if (p.kind == "offset") ++offsets;
    if (p.valid) {
      EXPECT_LE(p.errors.back(), 1e-10);
    }
    if (!p.valid && p.reason == std::string("active set changed")) {
      EXPECT_FALSE(p.culprit.empty());
    }
  }
  EXPECT_EQ(refs, c.lp());
  EXPECT_EQ(dense, static_cast<int>(c.dense_tau.size()));
  EXPECT_EQ(offsets, dense * 2 * c.np);
  EXPECT_EQ(static_cast<int>(s.references.size()), c.lp());
  std::ostringstream txt, csv;
  feedback_analysis::print_theta_scan(s, txt);
  feedback_analysis::write_theta_scan_csv(s, csv);
  EXPECT_NE(txt.str().find("summary: references exact"), std::string::npos);
  const std::string rows = csv.str();
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), static_cast<long>(s.points.size()) + 1);
}

TEST(ThetaScan, NamesFollowTheAppendixEOrdering) {
  const Catalog& c = feedback_law::test::rocket_car();
  const sensitivity::Layout& L = c.layout;
  EXPECT_EQ(feedback_analysis::constraint_name(c, L.defect(2, 1)), "defect(state 1, arc 2)");
  EXPECT_EQ(feedback_analysis::constraint_name(c, L.initial(1)), "initial 1");
  EXPECT_EQ(feedback_analysis::constraint_name(c, L.final(0)), "final 0");
  if (L.nc > 0) {
    EXPECT_EQ(feedback_analysis::constraint_name(c, L.path(3, 0)), "path 0 @ 3");
  }
  EXPECT_EQ(feedback_analysis::variable_name(c, L.u(4, 0)), "u(4,0)");
  EXPECT_EQ(feedback_analysis::variable_name(c, L.x(2, 1)), "x(2,1)");
  if (L.free_duration) {
    EXPECT_EQ(feedback_analysis::variable_name(c, L.td()), "t_d");
  }
}
