// Diagnosis of the feedback law Theta along the catalog's own nominal (gnc analyze theta-scan):
// Theta at every T_dense parameter p0(tau) (5.79), at every reference's p0(i) (which must return
// z0(i) exactly) and at small steps off them, with per point the reference(s) used, the outcome
// of Algorithm 1, the error history, the constraint or bound that ended it, and the active sets
// of the neighbouring references.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/feedback_law/theta.hpp"
#include "gnc/sensitivity/constraint_function.hpp"

namespace gnc::feedback_analysis {

struct ThetaScanOptions {
  feedback_law::ThetaOptions theta;       // as flown (tolerance, iterations, criteria)
  std::vector<double> steps{1e-3};        // relative offsets: p_j += step * max(|p0_j|, floor_j) ...
  bool offsets = true;                    // ... in every parameter direction, both signs
};

struct ThetaScanPoint {
  std::string kind;        // "reference", "dense", "offset"
  int index = -1;          // reference index (kind reference) or T_dense index (dense, offset)
  int parameter = -1;      // offset direction, -1 otherwise
  double step = 0.0;       // signed relative offset
  double tau = 0.0;        // tau of the point's base parameter
  feedback_law::NearestReference reference;
  bool interpolated = false;
  bool same_active_set = true;  // of reference.lower and reference.upper
  bool valid = false;
  bool exact = false;      // kind reference: z equals z0(i) bit for bit
  std::string reason;
  int iterations = 0;
  std::vector<double> errors;   // max |g_a| after the Taylor step and each corrector step
  std::string culprit;          // what ended the corrector (constraint or bound, decoded)
  double culprit_value = 0.0;   // its value at the last iterate
  std::string worst;            // active constraint with max |g_a| at the first iterate
};

struct ReferenceActiveSet {
  int reference = 0;
  double tau = 0.0;
  int n_active_constraints = 0;  // equalities + active inequalities
  int n_active_inequalities = 0;
  int n_active_bounds = 0;
  std::vector<std::string> added, removed;  // against the previous reference (decoded names)
};

struct ThetaScan {
  std::vector<ThetaScanPoint> points;
  std::vector<ReferenceActiveSet> references;
};

// Names a constraint index m or variable index of the catalog's layout (Appendix E):
// "defect(state 3, arc 7)", "initial 2", "final 1", "path 0 @ 40", "u(12,0)", "x(5,3)", "t_d".
std::string constraint_name(const feedback_law::Catalog& c, int m);
std::string variable_name(const feedback_law::Catalog& c, int i);

ThetaScan theta_scan(const feedback_law::Catalog& catalog, const sensitivity::ConstraintFunction& g,
                     const ThetaScanOptions& options = {});

// Readable table (one line per point) and the active-set summary.
void print_theta_scan(const ThetaScan& scan, std::ostream& out);
// CSV with one row per point (errors joined by ';').
void write_theta_scan_csv(const ThetaScan& scan, std::ostream& out);

}  // namespace gnc::feedback_analysis
