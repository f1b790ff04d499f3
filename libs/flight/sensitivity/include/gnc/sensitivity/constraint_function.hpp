// The constraint function G(z, p) of a transcribed NLP, as Algorithm 1 needs it online.
#pragma once

#include <Eigen/Core>

namespace gnc::sensitivity {

class ConstraintFunction {
 public:
  virtual ~ConstraintFunction() = default;
  // g(z, p) in the ordering of Appendix E (E.7): equalities first, then inequalities <= 0.
  virtual void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const = 0;
};

}  // namespace gnc::sensitivity
