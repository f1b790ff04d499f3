// From a planned bank profile to the bank commands that make the simulation's attitude loop fly
// it (guidance::attitude_rates: a rate demand r_d = R tanh((kp e + ki I) / R) from the angle error e
// and its integral I, a bank acceleration A tanh(kd (r_d - sigma_dot) / A)). For a smooth
// profile sigma(t) the loop's inverse is exact:
//   r_d = sigma_dot + (A / kd) atanh(sigma_ddot / A),   e = (R atanh(r_d / R) - ki I) / kp,
//   command = sigma + e (wrapped to (-180, 180] deg),
// evaluated at the middle of each lockstep step, since the command is held over the step. The
// oracle's profiles keep |sigma_dot| and |sigma_ddot| at half and 0.6 of the loop's limits
// (oracle_problem.hpp), so |e| stays below the loop's 10 deg window where it takes the short way
// (and a profile through +-180 deg is flown through it).
#pragma once

#include <vector>

#include "gnc/scenario/scenario.hpp"
#include "gnc/guidance/attitude_loop.hpp"

namespace gnc::oracle {

// A bank profile with piecewise-linear acceleration: knots t_i (increasing, from 0) with the
// acceleration a_i, starting at (sigma0, rate0); sigma and its rate are the exact integrals (the
// oracle's RK4 integrates them exactly, polynomials of degree 3). After the last knot the bank is
// held at its final value (rate and acceleration zero).
class BankProfile {
 public:
  BankProfile(std::vector<double> time_s, std::vector<double> accel_rps2, double sigma0_rad, double rate0_rps);
  struct Value {
    double sigma, rate, accel;  // [rad], [rad/s], [rad/s^2]
  };
  Value at(double t) const;
  double end_s() const { return t_.back(); }

 private:
  std::vector<double> t_, a_, sigma_, rate_;  // sigma_, rate_ at the knots
};

// The command of every lockstep tick k (time k step_s, for k step_s <= end_s) as an open-loop
// schedule [time_s, bank_deg] (scenario::open_loop_bank_deg then returns it exactly at the tick).
std::vector<scenario::BankPoint> command_schedule(const BankProfile& profile, const guidance::AttitudeLoopConfig& loop,
                                                  double step_s, double end_s);

}  // namespace gnc::oracle
