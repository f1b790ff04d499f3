// The near-optimal feedback law Theta(p), online phase (thesis Algorithm 3): weighted nearest
// reference on T_nom refined on T_dense (5.79), sensitivities interpolated at the reference
// (5.6.3), Taylor step (5.13b) and feasibility corrector (5.17) with the abort criteria of
// Section 5.5.3 (Algorithm 1, gnc::sensitivity::realtime_update). Portable, no exceptions;
// after the first calls no heap allocation unless the active-set size of the interpolated
// reference changes.
#pragma once

#include <Eigen/Core>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/feedback_law/nearest_reference.hpp"
#include "gnc/sensitivity/constraint_function.hpp"
#include "gnc/sensitivity/realtime_update.hpp"

namespace gnc::feedback_law {

struct ThetaOptions {
  sensitivity::RealtimeOptions realtime;  // tolerance, at most 15 iterations, abort criteria
  bool interpolate = true;                // (5.76) between the neighbouring references
};

struct ThetaTimings {  // seconds, the breakdown of thesis Table 6.6
  double nearest_search = 0.0;
  double interpolation = 0.0;  // sensitivity interpolation at tau(r)
  double p_step = 0.0;         // Taylor step (5.13b)
  double q_step = 0.0;         // corrector steps (5.17)
  double constraints = 0.0;    // evaluations of G(z, p) (and g_a, checks)
  double total = 0.0;
};

struct ThetaResult {
  // Feasible: the corrector converged (max |g_a| <= tolerance) with no inactive inequality or
  // bound violated. Every other outcome is invalid and must not be flown.
  bool valid = false;
  sensitivity::RealtimeStatus status = sensitivity::RealtimeStatus::BadInput;
  const char* reason = "not run";      // sensitivity::to_string(status)
  NearestReference reference;          // tau(r), the references used and the weight s
  bool interpolated = false;           // false: reference.lower used unchanged
  int iterations = 0;                  // corrector iterations after the Taylor step
  double error = 0.0;                  // max |g_a| at the returned z
  sensitivity::RealtimeResult realtime;  // z (the adapted solution), mu, history
  ThetaTimings timings;

  const Eigen::VectorXd& z() const { return realtime.z; }
};

class Theta {
 public:
  // catalog and g must outlive the Theta; g is G(z, p) of the catalog's layout (e.g. a
  // sensitivity::Transcription of the problem).
  Theta(const Catalog& catalog, const sensitivity::ConstraintFunction& g, const ThetaOptions& options = {});

  // Runs Algorithm 3 for p (catalog.np entries); the result is owned by the Theta and
  // overwritten by the next call.
  const ThetaResult& update(const Eigen::VectorXd& p, sensitivity::RealtimeClock clock = {});

  // The reference update(p) starts from (Algorithm 3, lines 3-5); p must have catalog.np entries.
  NearestReference nearest(const Eigen::VectorXd& p) const { return search_.find(p.data()); }

  const Catalog& catalog() const { return c_; }
  const ThetaOptions& options() const { return options_; }

 private:
  const Catalog& c_;
  const sensitivity::ConstraintFunction& g_;
  ThetaOptions options_;
  NearestSearch search_;
  sensitivity::SensitivityData interpolated_;
  Eigen::VectorXd scratch_;
  sensitivity::RealtimeWorkspace workspace_;
  ThetaResult result_;
};

}  // namespace gnc::feedback_law
