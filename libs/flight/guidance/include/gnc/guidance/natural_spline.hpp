// Natural cubic spline through (x_i, y_i), x strictly increasing: value, first and second
// derivative at any x; outside [x_0, x_n] the value is held at the end point and both
// derivatives are zero (the guidance holds a reference constant beyond its ends).
#pragma once

#include <cstddef>
#include <vector>

namespace gnc::guidance {

struct SplinePoint {
  double value = 0.0;
  double d1 = 0.0;  // dy/dx
  double d2 = 0.0;  // d2y/dx2
};

class NaturalSpline {
 public:
  NaturalSpline() = default;
  // x strictly increasing, x.size() == y.size() >= 2 (checked by the caller).
  NaturalSpline(std::vector<double> x, std::vector<double> y);

  SplinePoint eval(double x) const;
  bool empty() const { return x_.empty(); }
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }

 private:
  std::size_t interval(double x) const;  // i with x_i <= x <= x_{i+1}

  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> m_;  // second derivatives at the knots (m_0 = m_n = 0)
};

}  // namespace gnc::guidance
