#include "gnc/rocket_car/study.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace gnc::rocket_car {

sensitivity::Layout layout(int lu, int arcs) {
  sensitivity::Layout L;
  L.nx = 2;
  L.nu = 1;
  L.nc = 0;
  L.n_initial = 2;
  L.n_final = 2;
  L.free_duration = false;
  L.tau = sensitivity::equidistant_grid(lu);
  L.nodes = sensitivity::shooting_nodes(lu, arcs);
  return L;
}

ocp::SolverOptions study_solver_options() {
  ocp::SolverOptions o;
  o.tol = 1e-13;
  o.constr_viol_tol = 1e-13;
  o.dual_inf_tol = 1e-12;
  o.use_scaling = false;
  return o;
}

Nominal solve(int lu, int arcs, const Eigen::VectorXd& p, const ocp::SolverOptions& options) {
  Nlp nlp(RocketCar{}, layout(lu, arcs), p);
  nlp.set_start_from_controls(Eigen::MatrixXd::Zero(lu, 1), Eigen::Vector2d(p[kRs], p[kVs]), p[kTd]);
  ocp::NlpSolution s = ocp::solve(nlp, options);
  if (!s.success)
    throw std::runtime_error("rocket car (lu " + std::to_string(lu) + ", arcs " + std::to_string(arcs) +
                             "): Ipopt returned " + s.status_name);
  ocp::KktPoint k = ocp::kkt_point(nlp, s);
  ocp::SensitivityAnalysis a = ocp::analyse(k);
  return Nominal{std::move(nlp), std::move(s), std::move(k), std::move(a)};
}

Eigen::VectorXd controls(const sensitivity::Layout& L, const Eigen::VectorXd& z) {
  Eigen::VectorXd u(L.lu());
  for (int i = 0; i < L.lu(); ++i) u[i] = z[L.u(i, 0)];
  return u;
}

Eigen::MatrixXd control_sensitivities(const sensitivity::Layout& L, const Eigen::MatrixXd& dzdp) {
  Eigen::MatrixXd S(L.lu(), dzdp.cols());
  for (int i = 0; i < L.lu(); ++i) S.row(i) = dzdp.row(L.u(i, 0));
  return S;
}

double switching_tau(const sensitivity::Layout& L, const Eigen::VectorXd& z) {
  for (int i = 0; i + 1 < L.lu(); ++i) {
    const double a = z[L.u(i, 0)], b = z[L.u(i + 1, 0)];
    if ((a > 0) != (b > 0)) return L.tau[i] + a / (a - b) * (L.tau[i + 1] - L.tau[i]);
  }
  return std::nan("");
}

Eigen::Vector2d open_loop_terminal_error(const sensitivity::Layout& L, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& p) {
  const sensitivity::Layout ss = layout(L.lu(), 1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(ss.nz());
  z.head(ss.lu()) = u;
  z[ss.x(0, 0)] = p[kRs];
  z[ss.x(0, 1)] = p[kVs];
  z[ss.x(1, 0)] = p[kRf];
  z[ss.x(1, 1)] = p[kVf];
  Eigen::VectorXd g;
  sensitivity::Transcription<RocketCar>(RocketCar{}, ss).evaluate(z, p, g);
  return Eigen::Vector2d(g[ss.defect(0, 0)], g[ss.defect(0, 1)]);
}

StudyResult run_study(const StudyOptions& o) {
  const Eigen::VectorXd p0 = nominal_parameters();
  const int lu = o.grid_points;
  Nominal ss = solve(lu, 1, p0);
  Nominal fd = solve(lu, lu - 1, p0);
  StudyResult r;
  r.grid_points = lu;
  r.tau = Eigen::Map<const Eigen::VectorXd>(ss.nlp.layout().tau.data(), lu);
  r.u_ss = controls(ss.nlp.layout(), ss.solution.z);
  r.u_fd = controls(fd.nlp.layout(), fd.solution.z);
  r.switch_tau_ss = switching_tau(ss.nlp.layout(), ss.solution.z);
  r.switch_tau_fd = switching_tau(fd.nlp.layout(), fd.solution.z);
  r.objective_ss = ss.solution.f;
  r.objective_fd = fd.solution.f;
  r.iterations_ss = ss.solution.iterations;
  r.iterations_fd = fd.solution.iterations;
  r.dudp_ss = control_sensitivities(ss.nlp.layout(), ss.sensitivity.data.dzdp);
  r.dudp_fd = control_sensitivities(fd.nlp.layout(), fd.sensitivity.data.dzdp);
  r.dfdp_ss = ss.sensitivity.dfdp;
  r.dfdp_fd = fd.sensitivity.dfdp;

  Eigen::VectorXd p = p0;
  p[kRs] += o.dr_s;
  p[kVs] += o.dv_s;
  sensitivity::RealtimeOptions ro;
  ro.tolerance = 0.0;
  ro.check_contraction = false;
  ro.check_defects = false;
  ro.max_iterations = o.iterations;
  ro.broyden = false;  // Table 5.1 is the fixed-matrix corrector (5.17)
  const sensitivity::RealtimeResult rs = sensitivity::realtime_update(ss.sensitivity.data, ss.nlp.transcription(), p, ro);
  const sensitivity::RealtimeResult rf = sensitivity::realtime_update(fd.sensitivity.data, fd.nlp.transcription(), p, ro);
  const int rows = static_cast<int>(std::min(rs.history.size(), rf.history.size()));
  for (int k = 1; k <= rows; ++k) {
    TableRow row;
    row.k = k;
    row.ss_dr_f = rs.history[k - 1].defect_norms[0];
    row.ss_dv_f = rs.history[k - 1].defect_norms[1];
    row.fd_defect_r = rf.history[k - 1].defect_norms[0];
    row.fd_defect_v = rf.history[k - 1].defect_norms[1];
    sensitivity::RealtimeOptions rk = ro;
    rk.max_iterations = k;
    const sensitivity::RealtimeResult zk = sensitivity::realtime_update(fd.sensitivity.data, fd.nlp.transcription(), p, rk);
    const Eigen::Vector2d e = open_loop_terminal_error(fd.nlp.layout(), controls(fd.nlp.layout(), zk.z), p);
    row.fd_open_loop_dr_f = std::fabs(e[0]);
    row.fd_open_loop_dv_f = std::fabs(e[1]);
    r.table.push_back(row);
  }
  return r;
}

std::string to_text(const StudyResult& r) {
  std::ostringstream s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Rocket car (Problem 5.19), p0 = (e, c_D, r_s, v_s, r_f, v_f, t_d) = (0.3, 1, 0, 0, 1, 0, 3)\n"
                "RK4, linear controls, %d equidistant grid points\n"
                "objective: single shooting %.12f (%d Ipopt iterations), full discretisation %.12f (%d)\n"
                "switching point tau: single shooting %.6f, full discretisation %.6f\n\n",
                r.grid_points, r.objective_ss, r.iterations_ss, r.objective_fd, r.iterations_fd, r.switch_tau_ss,
                r.switch_tau_fd);
  s << buf;
  s << "nominal control and single-shooting sensitivities du/dp\n";
  std::snprintf(buf, sizeof buf, "%6s %10s %10s", "tau", "u_ss", "u_fd");
  s << buf;
  for (int j = 0; j < kNumParams; ++j) {
    std::snprintf(buf, sizeof buf, " %10s", (std::string("du/d") + parameter_name(j)).c_str());
    s << buf;
  }
  s << "\n";
  for (int i = 0; i < r.tau.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%6.3f %10.6f %10.6f", r.tau[i], r.u_ss[i], r.u_fd[i]);
    s << buf;
    for (int j = 0; j < kNumParams; ++j) {
      std::snprintf(buf, sizeof buf, " %10.5f", r.dudp_ss(i, j));
      s << buf;
    }
    s << "\n";
  }
  s << "\nobjective sensitivity df/dp (5.71), single shooting / full discretisation\n";
  for (int j = 0; j < kNumParams; ++j) {
    std::snprintf(buf, sizeof buf, "  %-4s %12.6f %12.6f\n", parameter_name(j), r.dfdp_ss[j], r.dfdp_fd[j]);
    s << buf;
  }
  s << "\nAlgorithm 1 for dr_s = 0.2, dv_s = 0.2 (Table 5.1)\n";
  std::snprintf(buf, sizeof buf, "%3s %10s %10s | %10s %10s | %10s %10s\n", "k", "SS |dr_f|", "SS |dv_f|",
                "FD ||dr||", "FD ||dv||", "OL |dr_f|", "OL |dv_f|");
  s << buf;
  for (const TableRow& t : r.table) {
    std::snprintf(buf, sizeof buf, "%3d %10.6f %10.6f | %10.6f %10.6f | %10.6f %10.6f\n", t.k, t.ss_dr_f, t.ss_dv_f,
                  t.fd_defect_r, t.fd_defect_v, t.fd_open_loop_dr_f, t.fd_open_loop_dv_f);
    s << buf;
  }
  return s.str();
}

std::string to_json(const StudyResult& r) {
  nlohmann::json j;
  j["problem"] = "rocket-car";
  j["grid_points"] = r.grid_points;
  j["switch_tau"] = r.switch_tau_ss;
  j["switch_tau_fd"] = r.switch_tau_fd;
  j["objective_ss"] = r.objective_ss;
  j["objective_fd"] = r.objective_fd;
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  j["tau"] = vec(r.tau);
  j["u_ss"] = vec(r.u_ss);
  j["u_fd"] = vec(r.u_fd);
  nlohmann::json sens = nlohmann::json::object();
  for (int k = 0; k < kNumParams; ++k) {
    sens[parameter_name(k)] = {{"du_dp_ss", vec(r.dudp_ss.col(k))}, {"du_dp_fd", vec(r.dudp_fd.col(k))},
                               {"df_dp_ss", r.dfdp_ss[k]}, {"df_dp_fd", r.dfdp_fd[k]}};
  }
  j["sensitivities"] = sens;
  nlohmann::json it = nlohmann::json::array();
  for (const TableRow& t : r.table)
    it.push_back({{"k", t.k}, {"ss_dr_f", t.ss_dr_f}, {"ss_dv_f", t.ss_dv_f}, {"fd_defect_r", t.fd_defect_r},
                  {"fd_defect_v", t.fd_defect_v}, {"fd_open_loop_dr_f", t.fd_open_loop_dr_f},
                  {"fd_open_loop_dv_f", t.fd_open_loop_dv_f}});
  j["iterations"] = it;
  return j.dump(2);
}

}  // namespace gnc::rocket_car
