#include "gnc/entry_ocp/preparation_report.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/objective_split.hpp"
#include "gnc/plot/plot.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry_ocp {

namespace {

constexpr double kDeg = models::kDegToRad;

struct PathHistory {
  std::vector<double> t, q, d, n;  // W/m^2, Pa, -
};

PathHistory path_history(const entry::TimeProblem& pb, const Solved& s, const Eigen::VectorXd& p) {
  const sensitivity::Layout& L = s.nlp.layout();
  const Eigen::MatrixXd X = s.nlp.transcription().integrated_states(s.solution.z, p);
  const double td = s.solution.z[L.td()];
  const entry::PathLimits& lim = pb.config().limits;
  PathHistory h;
  for (int i = 0; i < L.lu(); ++i) {
    double c[entry::kNumPath];
    const double u = s.solution.z[L.u(i, 0)];
    const Eigen::VectorXd x = X.row(i).transpose();
    pb.path(x.data(), &u, p.data(), c);
    h.t.push_back(td * L.tau[i]);
    h.q.push_back((c[entry::kHeatFlux] + 1.0) * lim.heat_flux);
    h.d.push_back((c[entry::kDynamicPressure] + 1.0) * lim.dynamic_pressure);
    h.n.push_back((c[entry::kLoadFactor] + 1.0) * lim.load_factor);
  }
  return h;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

NominalFigures nominal_figures(const entry::TimeProblem& pb, const Solved& s, const Eigen::VectorXd& p) {
  const sensitivity::Layout& L = s.nlp.layout();
  NominalFigures f;
  f.duration_s = s.solution.z[L.td()];
  f.final_velocity = s.solution.z[L.x(L.lx() - 1, entry::kXV)];
  f.objective = s.solution.f;
  f.split = objective_split(pb, L, s.solution.z, p);
  const PathHistory h = path_history(pb, s, p);
  const entry::PathLimits& lim = pb.config().limits;
  f.max_heat_flux = max_of(h.q);
  f.max_dynamic_pressure = max_of(h.d);
  f.max_load_factor = max_of(h.n);
  f.heat_margin = 1.0 - f.max_heat_flux / lim.heat_flux;
  f.pressure_margin = 1.0 - f.max_dynamic_pressure / lim.dynamic_pressure;
  f.load_margin = 1.0 - f.max_load_factor / lim.load_factor;
  return f;
}

namespace {

// The catalog's metadata: a function of the problem and of the preparation's results only.
nlohmann::json metadata(const entry::TimeProblem& pb, const Eigen::VectorXd& p0, const Preparation& prep,
                        const PrepareOptions& o) {
  using nlohmann::json;
  const Solved& nom = prep.nominal.solved;
  const sensitivity::Layout& L = nom.nlp.layout();
  const NominalFigures f = nominal_figures(pb, nom, p0);
  const entry::ProblemConfig& c = pb.config();
  json j;
  j["problem"] = {{"name", prep.catalog.problem},
                  {"formulation", "Problem 6.15 (time domain, non-rotating planet)"},
                  {"parameters", json::array()},
                  {"target_velocity_mps", c.target_velocity},
                  {"max_final_velocity_mps", c.max_final_velocity},
                  {"weights", {c.weights.terminal_velocity, c.weights.heat, c.weights.vertical_lift, c.weights.bank_rate}},
                  {"normalisation",
                   {{"terminal_velocity", c.normalisation.terminal_velocity},
                    {"heat_flux_ref", c.normalisation.heat_flux_ref},
                    {"heat", c.normalisation.heat},
                    {"vertical_lift", c.normalisation.vertical_lift},
                    {"bank_rate", c.normalisation.bank_rate}}},
                  {"limits", {c.limits.heat_flux, c.limits.dynamic_pressure, c.limits.load_factor}}};
  for (int k = 0; k < entry::kNumParams; ++k)
    j["problem"]["parameters"].push_back(
        {{"name", entry::parameter_name(k)}, {"unit", entry::parameter_unit(k)}, {"nominal", p0[k]}});
  j["grid"] = {{"points", L.lu()},
               {"arcs", L.arcs()},
               {"method", method_name(o.grid.method)},
               {"refinement_passes", prep.nominal.passes},
               {"max_local_error", prep.nominal.max_error},
               {"error_ratio", prep.nominal.error_ratio},
               {"tau", L.tau}};
  j["nominal"] = {{"objective", f.objective},
                  {"terms", {f.split.term[0], f.split.term[1], f.split.term[2], f.split.term[3]}},
                  {"percent", {f.split.percent(0), f.split.percent(1), f.split.percent(2), f.split.percent(3)}},
                  {"duration_s", f.duration_s},
                  {"final_velocity_mps", f.final_velocity},
                  {"max_heat_flux_Wm2", f.max_heat_flux},
                  {"max_dynamic_pressure_Pa", f.max_dynamic_pressure},
                  {"max_load_factor", f.max_load_factor},
                  {"margins", {f.heat_margin, f.pressure_margin, f.load_margin}},
                  {"ipopt_iterations", nom.solution.iterations}};
  json subs = json::array();
  for (const SubProblem& sp : prep.subproblems)
    subs.push_back({{"tau", sp.tau},
                    {"grid_index", sp.grid_index},
                    {"ipopt_iterations", sp.solution.iterations},
                    {"status", sp.solution.status_name},
                    {"objective", sp.solution.f},
                    {"active", sp.analysis.data.na()},
                    {"weakly_active", sp.analysis.weakly_active},
                    {"kkt_rcond", sp.analysis.kkt_rcond}});
  j["subproblems"] = subs;
  if (!prep.left_out.empty()) {  // written only when there are (the catalogs without stay as they were)
    json out = json::array();
    for (const LeftOut& l : prep.left_out) out.push_back({{"tau", l.tau}, {"reason", l.reason}});
    j["left_out"] = out;
  }
  j["norm_weights"] = prep.catalog.weights;
  j["multipliers"] = o.multipliers;
  j["references"] = prep.catalog.lp();
  return j;
}

}  // namespace

std::string metadata_json(const entry::TimeProblem& pb, const Eigen::VectorXd& p0, const Preparation& prep,
                          const PrepareOptions& o) {
  return metadata(pb, p0, prep, o).dump(2);
}

std::string report_json(const entry::TimeProblem& pb, const Eigen::VectorXd& p0, const Preparation& prep,
                        const PrepareOptions& o) {
  nlohmann::json j = metadata(pb, p0, prep, o);
  nlohmann::json solve = nlohmann::json::array();
  for (const SubProblem& sp : prep.subproblems) solve.push_back(sp.solve_s);
  j["timing_s"] = {{"nominal", prep.nominal_s},
                   {"subproblems", prep.subproblems_s},
                   {"total", prep.wall_s},
                   {"jobs", o.jobs},
                   {"subproblem_solve", solve}};
  return j.dump(2);
}

std::vector<std::filesystem::path> write_nominal_plots(const entry::TimeProblem& pb, const Solved& s,
                                                       const Eigen::VectorXd& p, const std::filesystem::path& dir) {
  const sensitivity::Layout& L = s.nlp.layout();
  const Eigen::MatrixXd X = s.nlp.transcription().integrated_states(s.solution.z, p);
  const PathHistory h = path_history(pb, s, p);
  auto col = [&](int j, double scale) {
    std::vector<double> v(L.lu());
    for (int i = 0; i < L.lu(); ++i) v[i] = X(i, j) * scale;
    return v;
  };
  std::vector<double> u(L.lu());
  for (int i = 0; i < L.lu(); ++i) u[i] = s.solution.z[L.u(i, 0)] / kDeg;
  const std::vector<double>& t = h.t;
  std::vector<std::filesystem::path> out;

  plot::Figure control{"Nominal control (Problem 6.15), cf. thesis Figure 6.2", {}, 2, 1400, 600};
  control.panels.push_back({"bank rate", "t [s]", "sigma_dot [deg/s]", {{"u", t, u, "linespoints"}}});
  control.panels.push_back({"bank angle", "t [s]", "sigma [deg]", {{"sigma", t, col(entry::kXSigma, 1 / kDeg), "lines"}}});
  out.push_back(dir / "nominal_control.png");
  plot::write_png(control, out.back());

  plot::Figure states{"Nominal states, cf. thesis Figure 6.3", {}, 3, 1500, 900};
  states.panels.push_back({"altitude", "t [s]", "h [km]", {{"", t, col(entry::kXH, 1e-3)}}});
  states.panels.push_back({"longitude", "t [s]", "lambda [deg]", {{"", t, col(entry::kXLon, 1 / kDeg)}}});
  states.panels.push_back({"latitude", "t [s]", "phi [deg]", {{"", t, col(entry::kXLat, 1 / kDeg)}}});
  states.panels.push_back({"velocity", "t [s]", "v [m/s]", {{"", t, col(entry::kXV, 1.0)}}});
  states.panels.push_back({"flight-path angle", "t [s]", "gamma [deg]", {{"", t, col(entry::kXGamma, 1 / kDeg)}}});
  states.panels.push_back({"heading", "t [s]", "chi [deg]", {{"", t, col(entry::kXChi, 1 / kDeg)}}});
  out.push_back(dir / "nominal_states.png");
  plot::write_png(states, out.back());

  const entry::PathLimits& lim = pb.config().limits;
  auto flat = [&](double v) { return std::vector<double>(t.size(), v); };
  auto scaled = [](std::vector<double> v, double k) {
    for (double& x : v) x *= k;
    return v;
  };
  plot::Figure path{"Nominal path constraints (6.16e), cf. thesis Figure 6.4", {}, 3, 1500, 500};
  path.panels.push_back({"heat flux", "t [s]", "q [kW/m^2]",
                         {{"q", t, scaled(h.q, 1e-3)}, {"limit", t, flat(lim.heat_flux * 1e-3)}}});
  path.panels.push_back({"dynamic pressure", "t [s]", "d [kPa]",
                         {{"d", t, scaled(h.d, 1e-3)}, {"limit", t, flat(lim.dynamic_pressure * 1e-3)}}});
  path.panels.push_back({"load factor", "t [s]", "n [-]", {{"n", t, h.n}, {"limit", t, flat(lim.load_factor)}}});
  out.push_back(dir / "nominal_path.png");
  plot::write_png(path, out.back());
  return out;
}

}  // namespace gnc::entry_ocp
