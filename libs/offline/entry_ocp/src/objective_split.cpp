#include "gnc/entry_ocp/objective_split.hpp"

#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry_ocp {

ObjectiveSplit objective_split(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& z,
                               const Eigen::VectorXd& p) {
  ObjectiveSplit s;
  for (int k = 0; k < 4; ++k) {
    entry::ProblemConfig c = pb.config();
    entry::Weights& w = c.weights;
    double* weights[4] = {&w.terminal_velocity, &w.heat, &w.vertical_lift, &w.bank_rate};
    for (int j = 0; j < 4; ++j)
      if (j != k) *weights[j] = 0.0;
    const entry::TimeProblem one(pb.model(), c);
    s.term[k] = sensitivity::Transcription<entry::TimeProblem>(one, L).objective(z, p);
  }
  return s;
}

}  // namespace gnc::entry_ocp
