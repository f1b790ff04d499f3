// The YAML spellings of the scenario enumerations, in documented order.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::scenario {

const std::vector<std::pair<std::string, AtmosphereVariant>>& variant_names();
const std::vector<std::pair<std::string, WindModel>>& wind_model_names();
const std::vector<std::pair<std::string, GuidanceTarget>>& guidance_target_names();
const std::vector<std::pair<std::string, GuestLoss>>& guest_loss_names();
const std::vector<std::pair<std::string, UpdateMode>>& update_mode_names();
const std::vector<std::pair<std::string, FixedReference>>& fixed_reference_names();
const std::vector<std::pair<std::string, CatalogPlanet>>& catalog_planet_names();
const std::vector<std::pair<std::string, ReversalPath>>& reversal_path_names();
const std::vector<std::pair<std::string, ExternalRole>>& external_role_names();

// The same lists chosen by the enumeration's type (value_kinds.hpp: Choice<E>).
inline const auto& names_of(AtmosphereVariant) { return variant_names(); }
inline const auto& names_of(WindModel) { return wind_model_names(); }
inline const auto& names_of(GuidanceTarget) { return guidance_target_names(); }
inline const auto& names_of(GuestLoss) { return guest_loss_names(); }
inline const auto& names_of(UpdateMode) { return update_mode_names(); }
inline const auto& names_of(FixedReference) { return fixed_reference_names(); }
inline const auto& names_of(CatalogPlanet) { return catalog_planet_names(); }
inline const auto& names_of(ReversalPath) { return reversal_path_names(); }
inline const auto& names_of(ExternalRole) { return external_role_names(); }

}  // namespace gnc::scenario
