#include "demo_workload.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstring>

namespace leon2demo {
namespace {

volatile double g_in[8] = {0.7, 1.3, -2.25, 0.001, 3.0e5, 1.0e-3, 0.1, 12.5};
volatile std::int64_t g_iin[4] = {INT64_C(1234567890123456789), INT64_C(-987654321), INT64_C(-4611686018427387905),
                                  INT64_C(97)};

std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The 6x6 system: a fixed, diagonally dominant matrix with a right-hand side of ones.
Eigen::Matrix<double, 6, 6> lu_matrix(double s) {
  Eigen::Matrix<double, 6, 6> a;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) a(i, j) = 1.0 / (1.0 + i + 2.0 * j) + (i == j ? s : 0.0);
  return a;
}

}  // namespace

void Results::add(const char *name, double v, Kind kind) {
  if (n < kMax) entry[n++] = Entry{name, kind, false, bits_of(v)};
}

void Results::add_int(const char *name, std::int64_t v) {
  if (n < kMax) entry[n++] = Entry{name, Kind::Exact, true, static_cast<std::uint64_t>(v)};
}

Osc rk4_oscillator(Osc s, double omega, double zeta, double h, int steps) {
  auto f = [&](const Osc &y) { return Osc{y.v, -omega * omega * y.x - 2.0 * zeta * omega * y.v}; };
  for (int k = 0; k < steps; k++) {
    Osc k1 = f(s);
    Osc k2 = f(Osc{s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v});
    Osc k3 = f(Osc{s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v});
    Osc k4 = f(Osc{s.x + h * k3.x, s.v + h * k3.v});
    s.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return s;
}

Osc rk4_pendulum(Osc s, double h, int steps) {
  auto f = [](const Osc &y) { return Osc{y.v, -std::sin(y.x)}; };
  for (int k = 0; k < steps; k++) {
    Osc k1 = f(s);
    Osc k2 = f(Osc{s.x + 0.5 * h * k1.x, s.v + 0.5 * h * k1.v});
    Osc k3 = f(Osc{s.x + 0.5 * h * k2.x, s.v + 0.5 * h * k2.v});
    Osc k4 = f(Osc{s.x + h * k3.x, s.v + h * k3.v});
    s.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return s;
}

double workload() {
  Osc o = rk4_oscillator(Osc{g_in[1], 0.0}, 2.0, 0.05, 0.01, 100);
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Constant(o.x);
  Eigen::Matrix<double, 6, 1> x = lu_matrix(g_in[7]).partialPivLu().solve(b);
  return x.sum() + o.v;
}

void run_all(Results &r) {
  Osc o = rk4_oscillator(Osc{g_in[1], 0.0}, 2.0, 0.05, 0.01, 100);
  r.add("osc.x", o.x, Kind::Exact);
  r.add("osc.v", o.v, Kind::Exact);
  Osc p = rk4_pendulum(Osc{g_in[0], 0.0}, 0.05, 100);
  r.add("pend.x", p.x, Kind::Libm);
  r.add("pend.v", p.v, Kind::Libm);

  const Eigen::Matrix<double, 6, 6> a = lu_matrix(g_in[7]);
  const Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Ones();
  const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(a);
  const Eigen::Matrix<double, 6, 1> x = lu.solve(b);
  static const char *const xn[6] = {"lu.x0", "lu.x1", "lu.x2", "lu.x3", "lu.x4", "lu.x5"};
  for (int i = 0; i < 6; i++) r.add(xn[i], x(i), Kind::Exact);
  r.add("lu.residual", (a * x - b).norm(), Kind::Exact);
  r.add("lu.det", lu.determinant(), Kind::Exact);

  const double u = g_in[0], w = g_in[2];
  r.add("sqrt", std::sqrt(g_in[4]), Kind::Exact);  // IEEE: correctly rounded everywhere
  r.add("sin", std::sin(u), Kind::Libm);
  r.add("cos", std::cos(w), Kind::Libm);
  r.add("exp", std::exp(w), Kind::Libm);
  r.add("log", std::log(g_in[4]), Kind::Libm);
  r.add("atan2", std::atan2(w, u), Kind::Libm);
  r.add("pow", std::pow(g_in[1], g_in[7]), Kind::Libm);
  r.add("powi", __builtin_powi(g_in[1], 7), Kind::Exact);  // __powidf2
  r.add("powi.neg", __builtin_powi(g_in[6], -5), Kind::Exact);

  const std::int64_t i0 = g_iin[0], i1 = g_iin[1], i2 = g_iin[2], i3 = g_iin[3];
  r.add_int("i64.div", i0 / i1);
  r.add_int("i64.mod", i0 % i1);
  r.add_int("i64.udiv", static_cast<std::int64_t>(static_cast<std::uint64_t>(i2) / static_cast<std::uint64_t>(i3)));
  r.add_int("i64.mul", i0 * i3);
  r.add_int("i64.shr", i2 >> static_cast<int>(i3 % 64));
  r.add("i64.to_double", static_cast<double>(i0), Kind::Exact);  // rounds: 61 significant bits
  r.add("u64.to_double", static_cast<double>(static_cast<std::uint64_t>(i2)), Kind::Exact);
  r.add_int("double.to_i64", static_cast<std::int64_t>(g_in[4] * g_in[4] * -g_in[7]));
  r.add("i64.to_float", static_cast<double>(static_cast<float>(i0)), Kind::Exact);
  r.add("workload", workload(), Kind::Exact);
}

}  // namespace leon2demo
