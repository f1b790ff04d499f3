#include "gnc/ocp/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <cmath>

namespace gnc::ocp {

const char* ipopt_status_name(int s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
    default: return "Unknown_Ipopt_Status";
  }
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInf = 1e20;

double finite(double v) { return std::isinf(v) ? (v > 0 ? kIpoptInf : -kIpoptInf) : v; }

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(Nlp& nlp, bool use_scaling, const NlpSolution* warm, NlpSolution& out)
      : nlp_(nlp), use_scaling_(use_scaling), warm_(warm), out_(out) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.n();
    m = nlp_.m();
    nnz_jac = static_cast<Index>(nlp_.jacobian_pattern().size());
    nnz_h = static_cast<Index>(nlp_.hessian_pattern().size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd zl, zu, gl, gu;
    nlp_.bounds(zl, zu, gl, gu);
    for (Index i = 0; i < n; ++i) {
      x_l[i] = finite(zl[i]);
      x_u[i] = finite(zu[i]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = finite(gl[i]);
      g_u[i] = finite(gu[i]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) {
      const Eigen::VectorXd z0 = warm_ ? warm_->z : nlp_.start();
      for (Index i = 0; i < n; ++i) x[i] = z0[i];
    }
    if (init_z) {
      if (!warm_) return false;
      for (Index i = 0; i < n; ++i) {
        z_L[i] = warm_->z_L[i];
        z_U[i] = warm_->z_U[i];
      }
    }
    if (init_lambda) {
      if (!warm_) return false;
      for (Index i = 0; i < m; ++i) lambda[i] = warm_->lambda[i];
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = nlp_.objective(vec(n, x));
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::VectorXd g;
    nlp_.gradient(vec(n, x), g);
    for (Index i = 0; i < n; ++i) grad[i] = g[i];
    return g.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::VectorXd gv;
    nlp_.constraints(vec(n, x), gv);
    for (Index i = 0; i < m; ++i) g[i] = gv[i];
    return gv.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      const Pattern& p = nlp_.jacobian_pattern();
      for (Index e = 0; e < nele; ++e) {
        iRow[e] = p[e].first;
        jCol[e] = p[e].second;
      }
      return true;
    }
    nlp_.jacobian_values(vec(n, x), values);
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number sigma, Index m, const Number* lambda, bool,
              Index nele, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      const Pattern& p = nlp_.hessian_pattern();
      for (Index e = 0; e < nele; ++e) {
        iRow[e] = p[e].first;
        jCol[e] = p[e].second;
      }
      return true;
    }
    nlp_.hessian_values(vec(n, x), sigma, vec(m, lambda), values);
    return true;
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    double alpha = 1.0;
    Eigen::VectorXd a, b;
    if (!use_scaling_ || !nlp_.scaling(alpha, a, b)) {
      obj_scaling = 1.0;
      use_x_scaling = use_g_scaling = false;
      return true;
    }
    obj_scaling = alpha;
    use_x_scaling = use_g_scaling = true;
    for (Index i = 0; i < n; ++i) x_scaling[i] = a[i];
    for (Index i = 0; i < m; ++i) g_scaling[i] = b[i];
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number f,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_.z = vec(n, x);
    out_.z_L = vec(n, z_L);
    out_.z_U = vec(n, z_U);
    out_.lambda = vec(m, lambda);
    out_.f = f;
  }

 private:
  static Eigen::VectorXd vec(Index n, const Number* x) { return Eigen::Map<const Eigen::VectorXd>(x, n); }
  Nlp& nlp_;
  bool use_scaling_;
  const NlpSolution* warm_;
  NlpSolution& out_;
};

}  // namespace

NlpSolution solve(Nlp& nlp, const SolverOptions& o, const NlpSolution* warm) {
  NlpSolution out;
  if (warm && (warm->z.size() != nlp.n() || warm->lambda.size() != nlp.m() || warm->z_L.size() != nlp.n() ||
               warm->z_U.size() != nlp.n()))
    warm = nullptr;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetStringValue("hessian_approximation", "exact");
  app->Options()->SetNumericValue("tol", o.tol);
  app->Options()->SetNumericValue("constr_viol_tol", o.constr_viol_tol);
  app->Options()->SetNumericValue("dual_inf_tol", o.dual_inf_tol);
  app->Options()->SetIntegerValue("max_iter", o.max_iter);
  app->Options()->SetNumericValue("acceptable_tol", o.acceptable_tol);
  app->Options()->SetIntegerValue("acceptable_iter", o.acceptable_iter);
  app->Options()->SetStringValue("honor_original_bounds", o.honor_original_bounds ? "yes" : "no");
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("nlp_scaling_method", o.use_scaling ? "user-scaling" : "none");
  if (warm) {
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("warm_start_bound_push", 1e-9);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    app->Options()->SetNumericValue("mu_init", 1e-9);
  }
  Ipopt::ApplicationReturnStatus st = app->Initialize("");  // do not read ./ipopt.opt
  if (st == Ipopt::Solve_Succeeded) {
    Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new Adapter(nlp, o.use_scaling, warm, out);
    st = app->OptimizeTNLP(tnlp);
    if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  }
  out.status = static_cast<int>(st);
  out.status_name = ipopt_status_name(out.status);
  out.success = st == Ipopt::Solve_Succeeded;
  return out;
}

}  // namespace gnc::ocp
