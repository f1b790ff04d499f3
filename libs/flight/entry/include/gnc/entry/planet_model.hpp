// The planet model of the entry problem's dynamics, and how a catalog records it.
// Problem 6.15 plans on a non-rotating planet with central gravity (Planet::guidance()); the
// catalog may also be prepared on the rotating planet, with or without J2 (eom_guidance.hpp,
// scenario key guidance.trajectory_update.catalog_planet). A catalog's problem identifier names
// its model: "mars_entry/time/multiple-shooting/81x20" for the thesis's non-rotating model (the identifier of every
// catalog before the option, so their bytes are unchanged), else the identifier followed by
// "/" and the model's name, "mars_entry/time/multiple-shooting/81x20/rotating_j2".
#pragma once

#include <string>

#include "gnc/models/constants.hpp"

namespace gnc::entry {

// "non_rotating", "rotating" (central gravity), "rotating_j2", "j2" (J2 without rotation).
const char* planet_model_name(const models::Planet& planet);

// The suffix of a catalog problem identifier for this model: "" for non_rotating, else "/" + name.
std::string problem_suffix(const models::Planet& planet);

// The model a catalog problem identifier names (non_rotating unless it ends in another model's suffix).
const char* problem_planet_model(const std::string& problem);

}  // namespace gnc::entry
