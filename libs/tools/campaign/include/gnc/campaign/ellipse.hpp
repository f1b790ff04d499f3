// Sigma ellipses of a two-dimensional scatter (thesis Figures 6.17 and 6.18): the sample mean and
// sample covariance (n - 1) of (x, y), and the k-sigma ellipse {p : (p - m)^T C^-1 (p - m) = k^2}
// (Mahalanobis distance k). Decision (docs/montecarlo.md): "1/2/3-sigma" means Mahalanobis distance
// 1, 2, 3; for a normal scatter they hold 39.3, 86.5 and 98.9 % of the points (1 - exp(-k^2 / 2)).
#pragma once

#include <vector>

namespace gnc::campaign {

struct Ellipse {
  double cx = 0.0, cy = 0.0;        // sample mean
  double sxx = 0.0, syy = 0.0, sxy = 0.0;  // sample covariance
  double major = 0.0, minor = 0.0;  // 1-sigma semi-axes: square roots of the covariance eigenvalues
  double angle_rad = 0.0;           // direction of the major axis from +x towards +y, in (-pi/2, pi/2]
};

// Throws std::invalid_argument for x, y of different lengths or fewer than 2 points.
Ellipse sigma_ellipse(const std::vector<double>& x, const std::vector<double>& y);

// POINTS points of the k-sigma ellipse, closed (the last equals the first).
void ellipse_outline(const Ellipse& e, double k, int points, std::vector<double>& x, std::vector<double>& y);

// Mahalanobis distance of (x, y) from the ellipse's mean under its covariance.
double mahalanobis(const Ellipse& e, double x, double y);

}  // namespace gnc::campaign
