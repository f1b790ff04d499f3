// Not-a-knot cubic spline fit: slopes s_i from the tridiagonal system (de Boor,
// "A Practical Guide to Splines", Ch. IV), interior rows
//   h_i s_{i-1} + 2 (h_{i-1} + h_i) s_i + h_{i-1} s_{i+1} = 3 (h_i d_{i-1} + h_{i-1} d_i),
// with h_i = x_{i+1} - x_i, d_i = (y_{i+1} - y_i) / h_i, and end rows forcing a continuous third
// derivative at x_1 and x_{n-2}.
#include "gnc/models/cubic_spline.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::models {
namespace {

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

}  // namespace

bool CubicSpline::fit(const std::vector<double>& x, const std::vector<double>& y,
                      Extrapolation extrapolation, std::string* error) {
  x_.clear();
  inv_step_ = 0.0;
  a_.clear();
  b_.clear();
  c_.clear();
  d_.clear();
  const std::size_t n = x.size();
  if (y.size() != n) return fail(error, "spline: x and y differ in length");
  if (n < 4) return fail(error, "spline: needs at least 4 points, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      return fail(error, "spline: non-finite value at point " + std::to_string(i));
    if (i > 0 && !(x[i] > x[i - 1]))
      return fail(error, "spline: x not strictly increasing at point " + std::to_string(i));
  }
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    del[i] = (y[i + 1] - y[i]) / h[i];
  }
  // Tridiagonal rows: lower l, diagonal m, upper u, right-hand side r.
  std::vector<double> l(n, 0.0), m(n, 0.0), u(n, 0.0), r(n, 0.0);
  m[0] = h[1];
  u[0] = h[0] + h[1];
  r[0] = ((h[0] + 2.0 * (h[0] + h[1])) * h[1] * del[0] + h[0] * h[0] * del[1]) / (h[0] + h[1]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    l[i] = h[i];
    m[i] = 2.0 * (h[i - 1] + h[i]);
    u[i] = h[i - 1];
    r[i] = 3.0 * (h[i] * del[i - 1] + h[i - 1] * del[i]);
  }
  const double ha = h[n - 3], hb = h[n - 2];
  l[n - 1] = ha + hb;
  m[n - 1] = ha;
  r[n - 1] = (hb * hb * del[n - 3] + (2.0 * (ha + hb) + hb) * ha * del[n - 2]) / (ha + hb);
  // Thomas algorithm.
  for (std::size_t i = 1; i < n; ++i) {
    const double f = l[i] / m[i - 1];
    m[i] -= f * u[i - 1];
    r[i] -= f * r[i - 1];
  }
  std::vector<double> s(n);
  s[n - 1] = r[n - 1] / m[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) s[i] = (r[i] - u[i] * s[i + 1]) / m[i];

  x_ = x;
  a_.assign(y.begin(), y.end() - 1);
  b_.assign(s.begin(), s.end() - 1);
  c_.resize(n - 1);
  d_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    c_[i] = (3.0 * del[i] - 2.0 * s[i] - s[i + 1]) / h[i];
    d_[i] = (s[i] + s[i + 1] - 2.0 * del[i]) / (h[i] * h[i]);
  }
  extrapolation_ = extrapolation;
  const double step = (x[n - 1] - x[0]) / static_cast<double>(n - 1);
  bool uniform = true;
  for (std::size_t i = 1; i + 1 < n && uniform; ++i)
    uniform = std::fabs(x[i] - (x[0] + static_cast<double>(i) * step)) <= 0.25 * step;
  if (uniform) inv_step_ = 1.0 / step;
  return true;
}

std::size_t CubicSpline::interval(double x) const {
  const std::size_t n = x_.size();
  if (inv_step_ > 0.0) {
    const double t = (x - x_[0]) * inv_step_;
    std::size_t i = t > 0.0 ? (t < static_cast<double>(n - 2) ? static_cast<std::size_t>(t) : n - 2) : 0;
    // The guess may be one off by rounding: settle it so that x_i <= x < x_{i+1} (clamped).
    while (i > 0 && x < x_[i]) --i;
    while (i + 2 < n && x >= x_[i + 1]) ++i;
    return i;
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  return i > n - 2 ? n - 2 : i;
}

}  // namespace gnc::models
