#include "gnc/sensitivity/layout.hpp"

#include <gtest/gtest.h>

#include <set>

using gnc::sensitivity::Layout;

namespace {

Layout make(int lu, int arcs, bool free_td) {
  Layout L;
  L.nx = 3;
  L.nu = 2;
  L.nc = 2;
  L.n_initial = 3;
  L.n_final = 1;
  L.free_duration = free_td;
  L.tau = gnc::sensitivity::equidistant_grid(lu);
  L.nodes = gnc::sensitivity::shooting_nodes(lu, arcs);
  return L;
}

}  // namespace

TEST(Layout, VariableOrderingIsAppendixE2) {
  const Layout L = make(7, 3, true);
  ASSERT_EQ(L.validate(), "");
  EXPECT_EQ(L.nz(), 2 * 7 + 3 * 4 + 1);  // (E.2)
  // Controls by channel then time, states by dimension then node, t_d last.
  EXPECT_EQ(L.u(0, 0), 0);
  EXPECT_EQ(L.u(6, 0), 6);
  EXPECT_EQ(L.u(0, 1), 7);
  EXPECT_EQ(L.x(0, 0), 14);
  EXPECT_EQ(L.x(3, 0), 17);
  EXPECT_EQ(L.x(0, 1), 18);
  EXPECT_EQ(L.td(), L.nz() - 1);
  std::set<int> seen;
  for (int i = 0; i < L.lu(); ++i)
    for (int j = 0; j < L.nu; ++j) seen.insert(L.u(i, j));
  for (int k = 0; k < L.lx(); ++k)
    for (int j = 0; j < L.nx; ++j) seen.insert(L.x(k, j));
  seen.insert(L.td());
  EXPECT_EQ(static_cast<int>(seen.size()), L.nz());
  EXPECT_EQ(*seen.rbegin(), L.nz() - 1);
}

TEST(Layout, ConstraintOrderingIsAppendixE7) {
  const Layout L = make(7, 3, false);
  EXPECT_EQ(L.n_defects(), 3 * 3);
  EXPECT_EQ(L.n_eq(), 9 + 3 + 1);
  EXPECT_EQ(L.ng(), 13 + 2 * 7);  // n_g = nx (lx-1) + nc lu + n_rs + n_rf
  EXPECT_EQ(L.defect(0, 1), 3);   // (E.4): state-major
  EXPECT_EQ(L.initial(0), 9);
  EXPECT_EQ(L.final(0), 12);
  EXPECT_EQ(L.path(0, 0), 13);    // (E.5): constraint-major
  EXPECT_EQ(L.path(0, 1), 20);
  EXPECT_EQ(L.path(6, 1), L.ng() - 1);
}

TEST(Layout, ShootingNodes) {
  EXPECT_EQ(gnc::sensitivity::shooting_nodes(11, 1), (std::vector<int>{0, 10}));
  EXPECT_EQ(gnc::sensitivity::shooting_nodes(11, 10).size(), 11u);
  EXPECT_EQ(gnc::sensitivity::shooting_nodes(81, 20)[1], 4);  // 20 arcs of 4 RK4 steps
  EXPECT_TRUE(gnc::sensitivity::shooting_nodes(5, 5).empty());
}

TEST(Layout, ValidateNamesTheProblem) {
  Layout L = make(5, 2, false);
  L.tau[2] = L.tau[1];
  EXPECT_NE(L.validate().find("tau"), std::string::npos);
  L = make(5, 2, false);
  L.nodes.back() = 3;
  EXPECT_NE(L.validate().find("nodes"), std::string::npos);
  L = make(5, 2, false);
  L.nu = 0;
  EXPECT_NE(L.validate().find("nu"), std::string::npos);
}

// Counts from a file (a catalog's header) whose nz() or ng() would overflow int are refused
// before anything multiplies them (found by fuzzing the catalog decoder: 805306370 states on 3
// nodes).
TEST(Layout, ValidateRefusesCountsBeyondInt) {
  Layout L = make(5, 2, false);
  L.nx = 805306370;
  EXPECT_NE(L.validate().find("more variables or constraints than an int counts"), std::string::npos);
  L = make(5, 2, false);
  L.nc = 1 << 30;
  EXPECT_NE(L.validate().find("than an int counts"), std::string::npos);
  L = make(5, 2, false);
  L.n_initial = L.n_final = (1 << 30) + 1;
  EXPECT_NE(L.validate().find("than an int counts"), std::string::npos);
  L = make(5, 2, false);
  L.nx = (2147483647 - 5 * 2 - 1) / 3;  // nz = nu lu + nx lx + 1 just inside int
  L.n_initial = L.n_final = L.nc = 0;
  EXPECT_EQ(L.validate(), "");
}
