#include "gnc/feedback_analysis/correction_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/plot/plot.hpp"

namespace gnc::feedback_analysis {

CorrectionSpace correction_space(const feedback_law::Catalog& c, const sensitivity::ConstraintFunction& g,
                                 const CorrectionSpaceOptions& o, const std::function<void(int, int)>& progress) {
  const ProblemSupport& support = problem_support(c);
  if (o.resolve && !support.resolve)
    throw std::runtime_error("catalog problem '" + c.problem + "' has no NLP re-solve for --resolve");
  feedback_law::Theta theta(c, g, o.theta);
  CorrectionSpace s;
  s.problem = c.problem;
  for (int j = 0; j < c.np; ++j) s.names.push_back(parameter_label(c, j));
  const int every = std::max(1, o.every);
  const int total = ((c.lp() + every - 1) / every) * c.np;
  int done = 0;
  for (int i = 0; i < c.lp(); i += every) {
    const Eigen::VectorXd& p0 = c.references[i].data.p0;  // (6.29)
    for (int j = 0; j < c.np; ++j) {
      CorrectionPoint pt;
      pt.reference = i;
      pt.tau = c.references[i].tau;
      pt.time = c.references[i].time;
      pt.direction = j;
      BoundaryOptions bo = o.boundary;
      bo.start = o.start_fraction * std::max(std::fabs(p0[j]), 1.0);
      auto search = [&](double sgn, auto&& admissible_at) {
        const Boundary b = find_boundary([&](double alpha) {
          Eigen::VectorXd p = p0;
          p[j] += sgn * alpha;  // (H.1) with d = e_j (6.32)
          return admissible_at(p);
        }, bo);
        pt.evaluations += b.evaluations;
        return sgn * b.alpha;
      };
      auto by_theta = [&](const Eigen::VectorXd& p) { return theta.update(p).valid; };
      pt.theta_max = search(+1.0, by_theta);
      pt.theta_min = search(-1.0, by_theta);
      pt.feasible_min = pt.feasible_max = std::nan("");
      if (o.resolve) {
        auto by_nlp = [&](const Eigen::VectorXd& p) { return support.resolve(c, o.context, p, i); };
        pt.feasible_max = search(+1.0, by_nlp);
        pt.feasible_min = search(-1.0, by_nlp);
      }
      s.points.push_back(pt);
      if (progress) progress(++done, total);
    }
  }
  return s;
}

std::string to_csv(const CorrectionSpace& s) {
  std::string out = "reference,tau,time_s,direction,parameter,theta_alpha_min,theta_alpha_max,feasible_alpha_min,feasible_alpha_max,evaluations\n";
  char buf[512];
  for (const CorrectionPoint& p : s.points) {
    std::snprintf(buf, sizeof buf, "%d,%.9g,%.9g,%d,%s,%.9g,%.9g,%.9g,%.9g,%d\n", p.reference, p.tau, p.time,
                  p.direction + 1, s.names[p.direction].c_str(), p.theta_min, p.theta_max, p.feasible_min,
                  p.feasible_max, p.evaluations);
    out += buf;
  }
  return out;
}

std::vector<std::filesystem::path> write_correction_space(const CorrectionSpace& s, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files{dir / "correction_space.csv"};
  {
    std::ofstream f(files[0]);
    if (!f) throw std::runtime_error(files[0].string() + ": cannot write");
    f << to_csv(s);
  }
  if (!plot::available()) return files;
  const int np = static_cast<int>(s.names.size());
  for (int first = 0, figure = 1; first < np; first += 6, ++figure) {
    plot::Figure fig;
    fig.title = "Correction space of Theta along the nominal (" + s.problem + ")";
    fig.columns = 3;
    fig.width_px = 1500;
    fig.height_px = 900;
    for (int j = first; j < std::min(np, first + 6); ++j) {
      plot::Panel panel;
      panel.title = "d_" + std::to_string(j + 1) + ": " + s.names[j];
      panel.xlabel = "normalised nominal time tau";
      panel.ylabel = "perturbation alpha";
      plot::Series lo{"Theta alpha_min", {}, {}, "linespoints"}, hi{"Theta alpha_max", {}, {}, "linespoints"};
      plot::Series flo{"feasible (NLP) min", {}, {}, "lines"}, fhi{"feasible (NLP) max", {}, {}, "lines"};
      for (const CorrectionPoint& p : s.points) {
        if (p.direction != j) continue;
        lo.x.push_back(p.tau), lo.y.push_back(p.theta_min);
        hi.x.push_back(p.tau), hi.y.push_back(p.theta_max);
        if (std::isfinite(p.feasible_min)) {
          flo.x.push_back(p.tau), flo.y.push_back(p.feasible_min);
          fhi.x.push_back(p.tau), fhi.y.push_back(p.feasible_max);
        }
      }
      panel.series = {lo, hi};
      if (!flo.x.empty()) panel.series.insert(panel.series.end(), {flo, fhi});
      fig.panels.push_back(panel);
    }
    files.push_back(dir / ("correction_space_" + std::to_string(figure) + ".png"));
    plot::write_png(fig, files.back());
  }
  return files;
}

}  // namespace gnc::feedback_analysis
