// A smooth NLP  min f(z)  s.t.  g_L <= g(z) <= g_U,  z_L <= z <= z_U  with exact first and
// second derivatives and structural sparsity, as the Ipopt adapter consumes it.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace gnc::ocp {

using Pattern = std::vector<std::pair<int, int>>;  // (row, column) entries

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int n() const = 0;
  virtual int m() const = 0;
  virtual void bounds(Eigen::VectorXd& z_l, Eigen::VectorXd& z_u, Eigen::VectorXd& g_l,
                      Eigen::VectorXd& g_u) const = 0;
  virtual Eigen::VectorXd start() const = 0;
  virtual double objective(const Eigen::VectorXd& z) = 0;
  virtual void gradient(const Eigen::VectorXd& z, Eigen::VectorXd& grad) = 0;
  virtual void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& g) = 0;
  virtual const Pattern& jacobian_pattern() const = 0;
  virtual void jacobian_values(const Eigen::VectorXd& z, double* values) = 0;
  // Lower triangle of the Hessian of sigma f + lambda^T g.
  virtual const Pattern& hessian_pattern() const = 0;
  virtual void hessian_values(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                              double* values) = 0;
  // Diagonal scaling (Appendix F, F.1): objective factor alpha, variable factors a, constraint
  // factors b. Returns false when the NLP is not to be scaled.
  virtual bool scaling(double& alpha, Eigen::VectorXd& a, Eigen::VectorXd& b) const = 0;
};

}  // namespace gnc::ocp
