// Nearest reference of the feedback law (thesis Algorithm 3, lines 3-5): the weighted distance
// (5.59) with the catalog's diagonal W, the closest reference on T_nom (5.79) and the
// refinement on the points of T_dense between its neighbours.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law {

// ||p - q||_W^2 = (p - q)^T W (p - q) with W = diag(w) (5.59).
double weighted_distance2(const std::vector<double>& w, const double* p, const double* q, int np);

struct NearestReference {
  int nominal = -1;     // arg min over T_nom (Algorithm 3, line 3)
  int dense = -1;       // index into T_dense of tau(r) (line 4)
  double tau = 0.0;     // tau(r)
  double distance2 = 0.0;  // ||p - p0(tau(r))||_W^2
  int lower = -1;       // reference interval [tau(lower), tau(upper)] that holds tau(r)
  int upper = -1;       // == lower when tau(r) is a reference or lies after the last one
  double s = 0.0;       // interpolation weight of `upper` in [0, 1[ (5.76)
};

// Precomputed search windows: for reference i the T_dense points in [tau(i-1), tau(i+1)]
// (from tau(i-1) to the end of T_dense for the last reference).
class NearestSearch {
 public:
  explicit NearestSearch(const Catalog& catalog);
  // p must have catalog.np entries.
  NearestReference find(const double* p) const;

 private:
  const Catalog& c_;
  std::vector<int> first_, last_;  // dense window per reference (inclusive)
  std::vector<int> ref_of_dense_;  // largest reference index with tau(i) <= dense_tau[k]
};

}  // namespace gnc::feedback_law
