#include "gnc/campaign/ellipse.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::campaign {

Ellipse sigma_ellipse(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("sigma_ellipse: x and y differ in length");
  if (x.size() < 2) throw std::invalid_argument("sigma_ellipse: needs at least 2 points");
  const double n = static_cast<double>(x.size());
  Ellipse e;
  for (size_t i = 0; i < x.size(); ++i) {
    e.cx += x[i];
    e.cy += y[i];
  }
  e.cx /= n;
  e.cy /= n;
  for (size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - e.cx, dy = y[i] - e.cy;
    e.sxx += dx * dx;
    e.syy += dy * dy;
    e.sxy += dx * dy;
  }
  e.sxx /= n - 1.0;
  e.syy /= n - 1.0;
  e.sxy /= n - 1.0;
  // Eigenvalues of the symmetric 2x2 covariance: mid +- sqrt(half^2 + sxy^2).
  const double mid = 0.5 * (e.sxx + e.syy);
  const double half = 0.5 * (e.sxx - e.syy);
  const double root = std::hypot(half, e.sxy);
  e.major = std::sqrt(mid + root);
  e.minor = std::sqrt(std::fmax(0.0, mid - root));
  e.angle_rad = 0.5 * std::atan2(2.0 * e.sxy, e.sxx - e.syy);
  return e;
}

void ellipse_outline(const Ellipse& e, double k, int points, std::vector<double>& x, std::vector<double>& y) {
  if (points < 3) throw std::invalid_argument("ellipse_outline: needs at least 3 points");
  x.assign(static_cast<size_t>(points), 0.0);
  y.assign(static_cast<size_t>(points), 0.0);
  const double c = std::cos(e.angle_rad), s = std::sin(e.angle_rad);
  const double two_pi = 6.283185307179586476925;
  for (int i = 0; i < points; ++i) {
    const double t = i == points - 1 ? 0.0 : two_pi * i / (points - 1);
    const double u = k * e.major * std::cos(t), v = k * e.minor * std::sin(t);
    x[static_cast<size_t>(i)] = e.cx + c * u - s * v;
    y[static_cast<size_t>(i)] = e.cy + s * u + c * v;
  }
}

double mahalanobis(const Ellipse& e, double x, double y) {
  const double det = e.sxx * e.syy - e.sxy * e.sxy;
  if (!(det > 0.0)) throw std::invalid_argument("mahalanobis: singular covariance");
  const double dx = x - e.cx, dy = y - e.cy;
  return std::sqrt((e.syy * dx * dx - 2.0 * e.sxy * dx * dy + e.sxx * dy * dy) / det);
}

}  // namespace gnc::campaign
