// Host-only CSV loaders (target gnc_models_io; not portable: file I/O and exceptions).
// Atmosphere: columns altitude_m, density_kgm3, sound_speed_mps. Aerodynamics: mach, cd, cl.
// A header line naming the columns is required (any order, extra columns ignored; '#' lines
// and blank lines skipped). Errors throw std::runtime_error with "FILE:LINE: column NAME: ...".
// The parse_* forms read the text of a file already in memory; `name` stands for the file in
// every message.
#pragma once

#include <string>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere.hpp"

namespace gnc::models {

AtmosphereTable load_atmosphere_csv(const std::string& path);
AeroTable load_aero_csv(const std::string& path);
AtmosphereTable parse_atmosphere_csv(const std::string& text, const std::string& name);
AeroTable parse_aero_csv(const std::string& text, const std::string& name);

}  // namespace gnc::models
