// An optimal control problem (gnc/sensitivity/problem.hpp) transcribed on a Layout
// (single shooting, multiple shooting or full discretisation, Section 4.4) at a fixed
// parameter p, as an Nlp with exact AD derivatives and the automatic scaling of Appendix F.
#pragma once

#include <limits>
#include <stdexcept>
#include <string>

#include "gnc/ocp/nlp.hpp"
#include "gnc/ocp/scaling.hpp"
#include "gnc/ocp/transcription_derivatives.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::ocp {

template <class Problem>
class OcpNlp : public Nlp {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Throws std::invalid_argument naming the inconsistent field.
  OcpNlp(const Problem& problem, const sensitivity::Layout& layout, const Eigen::VectorXd& p)
      : tr_(problem, checked(problem, layout, p)), d_(tr_), p_(p) {
    const int nz = layout.nz();
    z_l_ = Eigen::VectorXd::Constant(nz, -kInf);
    z_u_ = Eigen::VectorXd::Constant(nz, kInf);
    start_ = Eigen::VectorXd::Zero(nz);
    jac_pattern_ = d_.jacobian_pattern();
    hess_pattern_ = d_.hessian_pattern();
  }

  const sensitivity::Transcription<Problem>& transcription() const { return tr_; }
  const TranscriptionDerivatives<Problem>& derivatives() const { return d_; }
  const sensitivity::Layout& layout() const { return tr_.layout(); }
  const Eigen::VectorXd& parameters() const { return p_; }
  // Changing p keeps bounds and start point (re-solve at a perturbed parameter).
  void set_parameters(const Eigen::VectorXd& p) {
    if (p.size() != p_.size()) throw std::invalid_argument("OcpNlp: parameter vector size changed");
    p_ = p;
    cache_valid_ = false;
  }

  void set_control_bounds(int j, double lo, double hi) {
    for (int i = 0; i < layout().lu(); ++i) set_bound(layout().u(i, j), lo, hi);
  }
  void set_state_bounds(int j, double lo, double hi) {
    for (int k = 0; k < layout().lx(); ++k) set_bound(layout().x(k, j), lo, hi);
  }
  void set_duration_bounds(double lo, double hi) {
    if (!layout().free_duration) throw std::invalid_argument("OcpNlp: duration is fixed");
    set_bound(layout().td(), lo, hi);
  }
  void set_bound(int i, double lo, double hi) {
    z_l_[i] = lo;
    z_u_[i] = hi;
  }
  void set_start(const Eigen::VectorXd& z) {
    if (z.size() != start_.size()) throw std::invalid_argument("OcpNlp: start vector has wrong size");
    start_ = z;
  }
  // Start value from control values U (lu x nu): states integrated by single shooting from
  // x0, duration td (ignored when fixed).
  void set_start_from_controls(const Eigen::MatrixXd& U, const Eigen::VectorXd& x0, double td) {
    const sensitivity::Layout& L = layout();
    Eigen::VectorXd z = Eigen::VectorXd::Zero(L.nz());
    for (int i = 0; i < L.lu(); ++i)
      for (int j = 0; j < L.nu; ++j) z[L.u(i, j)] = U(i, j);
    if (L.free_duration) z[L.td()] = td;
    sensitivity::Layout ss = L;
    ss.nodes = {0, L.lu() - 1};
    Eigen::VectorXd zs = Eigen::VectorXd::Zero(ss.nz());
    zs.head(L.n_controls()) = z.head(L.n_controls());
    for (int j = 0; j < L.nx; ++j) zs[ss.x(0, j)] = x0[j];
    if (L.free_duration) zs[ss.td()] = td;
    const Eigen::MatrixXd X = sensitivity::Transcription<Problem>(tr_.problem(), ss).integrated_states(zs, p_);
    for (int k = 0; k < L.lx(); ++k)
      for (int j = 0; j < L.nx; ++j) z[L.x(k, j)] = X(L.nodes[k], j);
    start_ = z;
  }
  // Appendix F scaling with range r; off by default.
  void enable_scaling(double r = 1.0) {
    scale_ = compute_scaling(tr_, start_, p_, r);
    scaled_ = true;
  }
  const Eigen::VectorXd& lower() const { return z_l_; }
  const Eigen::VectorXd& upper() const { return z_u_; }

  // Nlp
  int n() const override { return layout().nz(); }
  int m() const override { return layout().ng(); }
  void bounds(Eigen::VectorXd& z_l, Eigen::VectorXd& z_u, Eigen::VectorXd& g_l,
              Eigen::VectorXd& g_u) const override {
    z_l = z_l_;
    z_u = z_u_;
    g_l = Eigen::VectorXd::Zero(m());
    g_u = Eigen::VectorXd::Zero(m());
    g_l.tail(m() - layout().n_eq()).setConstant(-kInf);  // (E.7b)
  }
  Eigen::VectorXd start() const override { return start_; }
  double objective(const Eigen::VectorXd& z) override { return first(z).f; }
  void gradient(const Eigen::VectorXd& z, Eigen::VectorXd& grad) override { grad = first(z).grad_f.head(n()); }
  void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& g) override { g = first(z).g; }
  const Pattern& jacobian_pattern() const override { return jac_pattern_; }
  void jacobian_values(const Eigen::VectorXd& z, double* values) override {
    const FirstOrder& fo = first(z);
    for (size_t e = 0; e < jac_pattern_.size(); ++e) values[e] = fo.jac(jac_pattern_[e].first, jac_pattern_[e].second);
  }
  const Pattern& hessian_pattern() const override { return hess_pattern_; }
  void hessian_values(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                      double* values) override {
    const Eigen::MatrixXd H = d_.hessian(z, p_, sigma, lambda);
    for (size_t e = 0; e < hess_pattern_.size(); ++e) values[e] = H(hess_pattern_[e].first, hess_pattern_[e].second);
  }
  bool scaling(double& alpha, Eigen::VectorXd& a, Eigen::VectorXd& b) const override {
    if (!scaled_) return false;
    alpha = scale_.alpha;
    a = scale_.a;
    b = scale_.b;
    return true;
  }

 private:
  static const sensitivity::Layout& checked(const Problem& pb, const sensitivity::Layout& L,
                                            const Eigen::VectorXd& p) {
    const std::string e = L.validate();
    if (!e.empty()) throw std::invalid_argument(e);
    if (L.nx != pb.nx || L.nu != pb.nu || L.nc != pb.nc || L.n_initial != pb.n_initial ||
        L.n_final != pb.n_final || L.free_duration != pb.free_duration)
      throw std::invalid_argument("layout: dimensions differ from the problem's");
    if (pb.nx > sensitivity::kMaxDim || pb.nu > sensitivity::kMaxDim || pb.nc > sensitivity::kMaxDim ||
        pb.n_initial > sensitivity::kMaxDim || pb.n_final > sensitivity::kMaxDim)
      throw std::invalid_argument("problem: a dimension exceeds kMaxDim");
    if (p.size() != pb.np) throw std::invalid_argument("parameter vector size differs from problem np");
    return L;
  }
  const FirstOrder& first(const Eigen::VectorXd& z) {
    if (!cache_valid_ || z.size() != cache_z_.size() || z != cache_z_) {
      d_.first_order(z, p_, cache_);
      cache_z_ = z;
      cache_valid_ = true;
    }
    return cache_;
  }

  sensitivity::Transcription<Problem> tr_;
  TranscriptionDerivatives<Problem> d_;
  Eigen::VectorXd p_, z_l_, z_u_, start_;
  Pattern jac_pattern_, hess_pattern_;
  Scaling scale_;
  bool scaled_ = false;
  FirstOrder cache_;
  Eigen::VectorXd cache_z_;
  bool cache_valid_ = false;
};

}  // namespace gnc::ocp
