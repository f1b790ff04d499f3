// The guidance modes a campaign compares, each a way to configure a dispersed case:
// - fixed_reference: drag tracking of the fixed nominal reference (trajectory_update.mode fixed);
// - open_loop: the nominal bank profile flown open loop (trajectory_update.mode open_loop with
//   the schedule of nominal_bank_schedule, the same for every case).
// A later mode (two_dof) is one more entry of make_modes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

struct GuidanceMode {
  std::string name;
  std::function<void(scenario::Scenario&)> configure;
};

// Names make_modes knows, in their canonical order.
const std::vector<std::string>& known_mode_names();

// The nominal bank profile: the signed realised bank of the fixed reference's design flight
// (nodes::design_fixed_reference on the base scenario) against time, reversals included.
std::vector<scenario::BankPoint> nominal_bank_schedule(const scenario::Scenario& base);

// The modes named, in the order given; throws std::invalid_argument for an unknown or repeated
// name. Computes the open-loop schedule once when open_loop is asked for.
std::vector<GuidanceMode> make_modes(const std::vector<std::string>& names, const scenario::Scenario& base);

}  // namespace gnc::campaign
