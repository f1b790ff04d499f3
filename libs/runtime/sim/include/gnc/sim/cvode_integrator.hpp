// SUNDIALS CVODE (Adams-Moulton, fixed-point iteration: the entry dynamics are not stiff) over
// an Eigen right-hand side. The environment simulation re-initialises it at every lockstep
// step, because the held bank command changes there (a discontinuity of the right-hand side).
#pragma once

#include <functional>
#include <memory>

#include <Eigen/Core>

namespace gnc::sim {

using OdeRhs = std::function<void(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx)>;

struct CvodeTolerances {
  double rtol = 1e-10;
  Eigen::VectorXd atol;  // per component; must have the state's size
};

struct CvodeStats {
  long steps = 0;
  long rhs_evaluations = 0;
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(int n, OdeRhs rhs, const CvodeTolerances& tol);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restarts the integration at (t0, x0): history is discarded.
  void reset(double t0, const Eigen::VectorXd& x0);
  // Integrates exactly to t (never past it). Throws std::runtime_error on a CVODE failure.
  void advance_to(double t);
  double time() const { return t_; }
  const Eigen::VectorXd& state() const { return x_; }
  CvodeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
  Eigen::VectorXd x_;
};

}  // namespace gnc::sim
