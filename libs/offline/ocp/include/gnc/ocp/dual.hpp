// Forward-mode automatic differentiation scalars for the scalar-templated model code:
// Dual<false> carries value and gradient, Dual<true> also the (dense, symmetric) Hessian.
// A default or double-constructed Dual is a constant: its derivative storage is empty and
// counts as zero. Eigen's nested AutoDiffScalar does not compile with abs() in Eigen 3.4,
// hence this small type. Intended for small local dimensions (one RK4 step, one boundary
// function); the transcription assembles the NLP derivatives from these local pieces.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace gnc::ocp::ad {

// N: the number of local variables, Eigen::Dynamic (sized at run time, heap storage) or fixed at
// compile time (stack storage, several times faster for the small local dimensions of one RK4
// step; a problem chooses it by specialising DualsFor, below). The arithmetic is the same.
template <bool Second, int N = Eigen::Dynamic>
struct Dual {
  static constexpr bool kFixed = N != Eigen::Dynamic;
  static constexpr int kHessian = Second ? N : 0;  // no Hessian storage for first order
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, kHessian, kHessian>;

  double v = 0.0;
  // Fixed size: zero until active (storage is copied with every result, so it is never left
  // indeterminate); dynamic: empty = zero.
  Vec g = empty<Vec>();  // gradient
  Mat H = empty<Mat>();  // Hessian (only with Second)
  bool active = false;  // fixed size only: g and H hold derivatives

  template <class M>
  static M empty() {
    if constexpr (kFixed) return M::Zero();
    else return M();
  }

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit, constants in model code
  // Independent variable number i of n (fixed size: n <= N, the rest of g stays zero).
  static Dual variable(double value, int i, int n) {
    Dual d(value);
    if constexpr (kFixed) {
      d.g = Vec::Unit(i);
      if constexpr (Second) d.H = Mat::Zero();
      d.active = true;
      (void)n;
    } else {
      d.g = Vec::Unit(n, i);
      if constexpr (Second) d.H = Mat::Zero(n, n);
    }
    return d;
  }
  bool constant() const {
    if constexpr (kFixed) return !active;
    else return g.size() == 0;
  }
  // Marks a result as carrying derivatives (fixed size; dynamic storage says so by its size).
  Dual& derived() {
    if constexpr (kFixed) active = true;
    return *this;
  }

  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  // Chain rule for y = phi(x): value f0, first derivative f1, second derivative f2.
  Dual chain(double f0, double f1, double f2) const {
    Dual r(f0);
    if (constant()) return r;
    r.g = f1 * g;
    if constexpr (Second) r.H = f1 * H + (f2 * g) * g.transpose();
    return r.derived();
  }

  friend Dual operator+(const Dual& a, const Dual& b) {
    if (b.constant()) return a + b.v;
    if (a.constant()) return b + a.v;
    Dual r(a.v + b.v);
    r.g = a.g + b.g;
    if constexpr (Second) r.H = a.H + b.H;
    return r.derived();
  }
  friend Dual operator+(Dual a, double b) { a.v += b; return a; }
  friend Dual operator+(double a, Dual b) { b.v += a; return b; }
  friend Dual operator-(const Dual& a) { return a * -1.0; }
  friend Dual operator-(const Dual& a, const Dual& b) { return a + (-b); }
  friend Dual operator-(Dual a, double b) { a.v -= b; return a; }
  friend Dual operator-(double a, const Dual& b) { return (-b) + a; }
  friend Dual operator*(const Dual& a, double b) {
    Dual r(a.v * b);
    if (a.constant()) return r;
    r.g = b * a.g;
    if constexpr (Second) r.H = b * a.H;
    return r.derived();
  }
  friend Dual operator*(double a, const Dual& b) { return b * a; }
  friend Dual operator*(const Dual& a, const Dual& b) {
    if (b.constant()) return a * b.v;
    if (a.constant()) return b * a.v;
    Dual r(a.v * b.v);
    r.g = a.v * b.g + b.v * a.g;
    if constexpr (Second) r.H = a.v * b.H + b.v * a.H + a.g * b.g.transpose() + b.g * a.g.transpose();
    return r.derived();
  }
  friend Dual operator/(const Dual& a, double b) { return a * (1.0 / b); }
  friend Dual operator/(const Dual& a, const Dual& b) {
    if (b.constant()) return a * (1.0 / b.v);
    return a * b.chain(1.0 / b.v, -1.0 / (b.v * b.v), 2.0 / (b.v * b.v * b.v));
  }
  friend Dual operator/(double a, const Dual& b) { return Dual(a) / b; }

  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }

  friend Dual abs(const Dual& a) { return a.chain(std::fabs(a.v), a.v > 0 ? 1.0 : (a.v < 0 ? -1.0 : 0.0), 0.0); }
  friend Dual fabs(const Dual& a) { return abs(a); }
  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return a.chain(s, 0.5 / s, -0.25 / (s * a.v));
  }
  friend Dual exp(const Dual& a) {
    const double e = std::exp(a.v);
    return a.chain(e, e, e);
  }
  friend Dual log(const Dual& a) { return a.chain(std::log(a.v), 1.0 / a.v, -1.0 / (a.v * a.v)); }
  friend Dual sin(const Dual& a) {
    const double s = std::sin(a.v);
    return a.chain(s, std::cos(a.v), -s);
  }
  friend Dual cos(const Dual& a) {
    const double c = std::cos(a.v);
    return a.chain(c, -std::sin(a.v), -c);
  }
  friend Dual tan(const Dual& a) {
    const double t = std::tan(a.v);
    const double s = 1.0 + t * t;
    return a.chain(t, s, 2.0 * t * s);
  }
  friend Dual atan(const Dual& a) {
    const double d = 1.0 / (1.0 + a.v * a.v);
    return a.chain(std::atan(a.v), d, -2.0 * a.v * d * d);
  }
  friend Dual asin(const Dual& a) {
    const double q = 1.0 / std::sqrt(1.0 - a.v * a.v);
    return a.chain(std::asin(a.v), q, a.v * q * q * q);
  }
  friend Dual acos(const Dual& a) {
    const double q = 1.0 / std::sqrt(1.0 - a.v * a.v);
    return a.chain(std::acos(a.v), -q, -a.v * q * q * q);
  }
  friend Dual tanh(const Dual& a) {
    const double t = std::tanh(a.v);
    const double s = 1.0 - t * t;
    return a.chain(t, s, -2.0 * t * s);
  }
  friend Dual pow(const Dual& a, double e) {
    return a.chain(std::pow(a.v, e), e * std::pow(a.v, e - 1.0), e * (e - 1.0) * std::pow(a.v, e - 2.0));
  }
  friend Dual pow(const Dual& a, const Dual& e) { return exp(e * log(a)); }
  friend Dual atan2(const Dual& y, const Dual& x) {
    // Locally atan2 differs from atan(y/x) or -atan(x/y) by a constant; use the well
    // conditioned quotient for the derivatives and std::atan2 for the value.
    Dual r = std::fabs(x.v) >= std::fabs(y.v) ? atan(y / x) : -atan(x / y);
    r.v = std::atan2(y.v, x.v);
    return r;
  }
};

using Dual1 = Dual<false>;
using Dual2 = Dual<true>;

inline double value_of(double x) { return x; }
template <bool S, int N>
double value_of(const Dual<S, N>& x) { return x.v; }

}  // namespace gnc::ocp::ad

namespace gnc::ocp {
// The AD scalars the transcription derivatives use for a problem: run-time sized by default; a
// problem with a small fixed number of step variables may specialise this with fixed-size duals
// (ad::Dual<false, N>, ad::Dual<true, N>, N >= the largest local dimension).
template <class Problem>
struct DualsFor {
  using First = ad::Dual1;
  using Second = ad::Dual2;
};
}  // namespace gnc::ocp

// Lets Eigen vectors of duals (e.g. the models' Vector3<S>) use norm(), dot(), cross().
namespace Eigen {
template <bool S, int N>
struct NumTraits<gnc::ocp::ad::Dual<S, N>> : NumTraits<double> {
  using Real = gnc::ocp::ad::Dual<S, N>;
  using NonInteger = gnc::ocp::ad::Dual<S, N>;
  using Nested = gnc::ocp::ad::Dual<S, N>;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3, MulCost = 3 };
};
}  // namespace Eigen
