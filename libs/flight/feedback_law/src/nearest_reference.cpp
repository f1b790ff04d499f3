#include "gnc/feedback_law/nearest_reference.hpp"

namespace gnc::feedback_law {

double weighted_distance2(const std::vector<double>& w, const double* p, const double* q, int np) {
  double d = 0.0;
  for (int j = 0; j < np; ++j) {
    const double e = p[j] - q[j];
    d += w[j] * e * e;  // (5.59)
  }
  return d;
}

NearestSearch::NearestSearch(const Catalog& c) : c_(c) {
  const int lp = c.lp();
  const int nd = static_cast<int>(c.dense_tau.size());
  ref_of_dense_.assign(nd, 0);
  for (int k = 0, i = 0; k < nd; ++k) {
    while (i + 1 < lp && c.references[i + 1].tau <= c.dense_tau[k]) ++i;
    ref_of_dense_[k] = i;
  }
  first_.assign(lp, 0);
  last_.assign(lp, nd - 1);
  for (int i = 0; i < lp; ++i) {
    const double lo = c.references[i > 0 ? i - 1 : 0].tau;
    int k = 0;
    while (k < nd && c.dense_tau[k] < lo) ++k;
    first_[i] = k;
    if (i + 1 < lp) {
      const double hi = c.references[i + 1].tau;
      int m = k;
      while (m + 1 < nd && c.dense_tau[m + 1] <= hi) ++m;
      last_[i] = m;
    }
  }
}

NearestReference NearestSearch::find(const double* p) const {
  NearestReference r;
  const int np = c_.np;
  double best = 0.0;
  for (int i = 0; i < c_.lp(); ++i) {  // (5.79) on T_nom
    const double d = weighted_distance2(c_.weights, p, c_.references[i].data.p0.data(), np);
    if (r.nominal < 0 || d < best) {
      best = d;
      r.nominal = i;
    }
  }
  r.dense = -1;
  for (int k = first_[r.nominal]; k <= last_[r.nominal]; ++k) {  // refinement on T_dense
    const double d = weighted_distance2(c_.weights, p, c_.dense_p.data() + static_cast<Eigen::Index>(k) * np, np);
    if (r.dense < 0 || d < r.distance2) {
      r.distance2 = d;
      r.dense = k;
    }
  }
  r.tau = c_.dense_tau[r.dense];
  r.lower = ref_of_dense_[r.dense];
  const double tl = c_.references[r.lower].tau;
  if (r.lower + 1 < c_.lp() && r.tau > tl) {
    r.upper = r.lower + 1;
    r.s = (r.tau - tl) / (c_.references[r.upper].tau - tl);
  } else {
    r.upper = r.lower;
    r.s = 0.0;
  }
  return r;
}

}  // namespace gnc::feedback_law
