// Interpolating cubic spline with not-a-knot end conditions (reproduces any cubic exactly),
// evaluated for any scalar type S: the interval is located with value_of(x), the cubic is
// evaluated in S, so derivatives propagate through AD types.
//
// Extrapolation outside [x_0, x_{n-1}] (chosen per spline):
//   Linear: value and slope of the end point continued as a straight line (second derivative 0);
//   Clamp:  the end value held constant (first and second derivative 0).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gnc/models/scalar.hpp"

namespace gnc::models {

enum class Extrapolation { Linear, Clamp };

template <class S>
struct SplineValue {
  S f;    // value
  S df;   // first derivative
  S d2f;  // second derivative
};

class CubicSpline {
 public:
  CubicSpline() = default;

  // Fits the spline through (x_i, y_i). Needs at least 4 points, strictly increasing finite x
  // and finite y. On failure returns false, leaves the spline empty and (if error is non-null)
  // describes the problem naming the offending index.
  bool fit(const std::vector<double>& x, const std::vector<double>& y,
           Extrapolation extrapolation, std::string* error = nullptr);

  bool empty() const { return x_.empty(); }
  std::size_t size() const { return x_.size(); }
  const std::vector<double>& knots() const { return x_; }
  Extrapolation extrapolation() const { return extrapolation_; }

  // Index i of the interval [x_i, x_{i+1}] holding x (clamped to the first/last interval).
  // On (nearly) uniform knots the index is computed from x and settled against the knots (the
  // same result as the binary search of other tables, in O(1)).
  std::size_t interval(double x) const;
  bool uniform_knots() const { return inv_step_ > 0.0; }

  // Where x lies: inside interval i (side 0), or below (-1) / above (+1) the table. One location
  // serves every spline fitted on the same knots (the atmosphere's ln rho and c, the CD and CL).
  struct Location {
    std::size_t i;
    int side;
  };
  Location locate(double x) const {
    if (x < x_.front()) return {0, -1};
    if (x > x_.back()) return {x_.size() - 1, 1};
    return {interval(x), 0};
  }

  template <class S>
  SplineValue<S> eval(const S& x) const { return eval_at(locate(value_of(x)), x); }
  // At x located by locate(value_of(x)) on this spline or one with the same knots.
  template <class S>
  SplineValue<S> eval_at(const Location& w, const S& x) const;
  // The value alone at x located by locate(value_of(x)): eval_at(w, x).f bit for bit, without
  // the derivatives (the guidance model's right-hand side reads only values).
  template <class S>
  S value_at(const Location& w, const S& x) const;
  template <class S>
  S value(const S& x) const { return value_at(locate(value_of(x)), x); }
  template <class S>
  S derivative(const S& x) const { return eval(x).df; }
  template <class S>
  S second_derivative(const S& x) const { return eval(x).d2f; }

 private:
  // Value and slope at the end point the extrapolation continues (side -1: x_0, +1: x_{n-1}).
  void end_point(int side, double& y, double& dy) const;

  // On interval i, with t = x - x_i: y = a_i + b_i t + c_i t^2 + d_i t^3.
  std::vector<double> x_, a_, b_, c_, d_;
  Extrapolation extrapolation_ = Extrapolation::Linear;
  double inv_step_ = 0.0;  // (n - 1) / (x_{n-1} - x_0) when every knot is within h/4 of uniform, else 0
};

inline void CubicSpline::end_point(int side, double& y, double& dy) const {
  const std::size_t n = x_.size();
  if (side < 0) {
    y = a_[0];
    dy = b_[0];
    return;
  }
  const double h = x_[n - 1] - x_[n - 2];
  y = a_[n - 2] + h * (b_[n - 2] + h * (c_[n - 2] + h * d_[n - 2]));
  dy = b_[n - 2] + h * (2.0 * c_[n - 2] + 3.0 * h * d_[n - 2]);
}

template <class S>
S CubicSpline::value_at(const Location& w, const S& x) const {
  if (w.side != 0) {
    double yk, dyk;
    end_point(w.side, yk, dyk);
    // Constants are formed as x * 0 + c so that AD derivative vectors have the size of x's.
    const S zero = x * 0.0;
    if (extrapolation_ == Extrapolation::Clamp) return S(zero + yk);
    return S(yk + dyk * (x - x_[w.i]));
  }
  const std::size_t i = w.i;
  const S t = x - x_[i];
  return a_[i] + t * (b_[i] + t * (c_[i] + t * d_[i]));
}

template <class S>
SplineValue<S> CubicSpline::eval_at(const Location& w, const S& x) const {
  const S f = value_at(w, x);
  if (w.side != 0) {
    double yk, dyk;
    end_point(w.side, yk, dyk);
    const S zero = x * 0.0;
    if (extrapolation_ == Extrapolation::Clamp) return {f, zero, zero};
    return {f, S(zero + dyk), zero};
  }
  const std::size_t i = w.i;
  const S t = x - x_[i];
  const S df = b_[i] + t * (2.0 * c_[i] + t * (3.0 * d_[i]));
  const S d2f = 2.0 * c_[i] + t * (6.0 * d_[i]);
  return {f, df, d2f};
}

}  // namespace gnc::models
