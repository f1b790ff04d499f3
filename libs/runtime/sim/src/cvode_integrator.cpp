#include "gnc/sim/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gnc::sim {

struct CvodeIntegrator::Impl {
  int n = 0;
  OdeRhs rhs;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  SUNNonlinearSolver nls = nullptr;
  Eigen::VectorXd xin, dxout;
  bool initialised = false;

  static int f(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->xin = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), self->n);
    self->rhs(t, self->xin, self->dxout);
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(ydot), self->n) = self->dxout;
    for (int i = 0; i < self->n; ++i)
      if (!std::isfinite(self->dxout[i])) return 1;  // recoverable: CVODE retries a smaller step
    return 0;
  }
};

namespace {
void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE ") + what + " failed (flag " + std::to_string(flag) + ")");
}
}  // namespace

CvodeIntegrator::CvodeIntegrator(int n, OdeRhs rhs, const CvodeTolerances& tol) : impl_(new Impl) {
  if (tol.atol.size() != n) throw std::invalid_argument("CvodeIntegrator: atol size differs from state size");
  impl_->n = n;
  impl_->rhs = std::move(rhs);
  impl_->xin.resize(n);
  impl_->dxout.resize(n);
  check(SUNContext_Create(nullptr, &impl_->ctx), "SUNContext_Create");
  impl_->y = N_VNew_Serial(n, impl_->ctx);
  impl_->atol = N_VNew_Serial(n, impl_->ctx);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl_->atol), n) = tol.atol;
  impl_->mem = CVodeCreate(CV_ADAMS, impl_->ctx);
  if (!impl_->mem) throw std::runtime_error("CVodeCreate failed");
  N_VConst(0.0, impl_->y);
  check(CVodeInit(impl_->mem, &Impl::f, 0.0, impl_->y), "CVodeInit");
  check(CVodeSetUserData(impl_->mem, impl_.get()), "CVodeSetUserData");
  check(CVodeSVtolerances(impl_->mem, tol.rtol, impl_->atol), "CVodeSVtolerances");
  impl_->nls = SUNNonlinSol_FixedPoint(impl_->y, 0, impl_->ctx);
  check(CVodeSetNonlinearSolver(impl_->mem, impl_->nls), "CVodeSetNonlinearSolver");
  check(CVodeSetMaxNumSteps(impl_->mem, 100000), "CVodeSetMaxNumSteps");
  x_ = Eigen::VectorXd::Zero(n);
}

CvodeIntegrator::~CvodeIntegrator() {
  CVodeFree(&impl_->mem);
  SUNNonlinSolFree(impl_->nls);
  N_VDestroy(impl_->y);
  N_VDestroy(impl_->atol);
  SUNContext_Free(&impl_->ctx);
}

void CvodeIntegrator::reset(double t0, const Eigen::VectorXd& x0) {
  if (x0.size() != impl_->n) throw std::invalid_argument("CvodeIntegrator::reset: state size");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n) = x0;
  check(CVodeReInit(impl_->mem, t0, impl_->y), "CVodeReInit");
  t_ = t0;
  x_ = x0;
}

void CvodeIntegrator::advance_to(double t) {
  if (t == t_) return;
  check(CVodeSetStopTime(impl_->mem, t), "CVodeSetStopTime");
  realtype tret = t_;
  while (tret < t) {
    int flag = CVode(impl_->mem, t, impl_->y, &tret, CV_NORMAL);
    check(flag, "CVode");
  }
  t_ = t;
  x_ = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n);
}

CvodeStats CvodeIntegrator::stats() const {
  CvodeStats s;
  CVodeGetNumSteps(impl_->mem, &s.steps);
  CVodeGetNumRhsEvals(impl_->mem, &s.rhs_evaluations);
  return s;
}

}  // namespace gnc::sim
