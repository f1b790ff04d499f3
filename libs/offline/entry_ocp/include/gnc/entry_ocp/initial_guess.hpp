// Initial guess of the entry NLP: a constant-bank flight of the problem's own dynamics (RK4,
// 0.5 s steps, sigma_dot = 0) from the initial state of p down to the terminal altitude h_f of
// p. The bank is chosen on a 5-degree scan of [-150, 150] deg as the one whose flight ends
// closest (great circle) to the terminal position of p; the duration is the flight time.
#pragma once

#include <Eigen/Core>

#include "gnc/entry_ocp/entry_nlp.hpp"

namespace gnc::entry_ocp {

struct ConstantBankGuess {
  double bank_rad = 0.0;
  double duration_s = 0.0;
  double miss_m = 0.0;           // great-circle distance to (lambda_f, phi_f) at h_f
  double final_velocity = 0.0;   // [m/s]
  bool reached = false;          // false: no scanned bank reached h_f within kMaxDuration
};

// One constant-bank flight; reached = false when h_f is not reached within kMaxDuration.
ConstantBankGuess fly_constant_bank(const entry::TimeProblem& problem, const Eigen::VectorXd& p, double bank_rad);

ConstantBankGuess best_constant_bank(const entry::TimeProblem& problem, const Eigen::VectorXd& p);

// Sets the NLP start: sigma = bank everywhere, sigma_dot = 0, states integrated from x(0) of p.
void set_constant_bank_start(EntryNlp& nlp, const ConstantBankGuess& guess);

}  // namespace gnc::entry_ocp
