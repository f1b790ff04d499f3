// The set-up message of the guest's online update from a scenario: the entry problem's
// parameters as the native trajectory-update node derives them (nodes::make_entry_problem's
// target velocity, nodes::entry_target, the vehicle mass, nodes::nominal_entry_parameters, the
// update period and latency in ticks) and where the catalog file is (its size is read here;
// over the link, or at `address` in guest memory); and the set-up of the guest's
// predictor-corrector (nodes::predictor_config, nodes::predictor_corrector_options: the native
// node's, less what the TrackerSetup carries).
#pragma once

#include <cstdint>
#include <string>

#include "gnc/scenario/scenario.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

// Throws std::runtime_error when the catalog file cannot be read or exceeds 4 GiB.
wire::UpdateSetup make_update_setup(const scenario::Scenario& s, const std::string& catalog_file,
                                    wire::CatalogSource source, std::uint32_t address);

wire::PredictorSetup make_predictor_setup(const scenario::Scenario& s, wire::PredictorRole role);

}  // namespace gnc::bridge
