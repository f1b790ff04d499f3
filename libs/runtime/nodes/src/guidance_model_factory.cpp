#include "gnc/nodes/guidance_model_factory.hpp"

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"

namespace gnc::nodes {

guidance::GuidanceModel make_guidance_model(const scenario::Scenario& s) {
  models::Vehicle v;
  v.mass = s.vehicle.mass_kg;
  v.area = s.vehicle.reference_area_m2;
  v.nose_radius = s.vehicle.nose_radius_m;
  const models::AtmosphereTable atmosphere = s.atmosphere.table == "builtin"
                                                 ? models::make_atmosphere(models::AtmosphereVariant::Nominal)
                                                 : models::load_atmosphere_csv(s.atmosphere.table);
  const models::AeroTable aero = s.aerodynamics.table == "builtin" ? models::AeroTable::representative()
                                                                   : models::load_aero_csv(s.aerodynamics.table);
  return models::make_entry_model(models::Planet::guidance(), v, atmosphere, aero);
}

}  // namespace gnc::nodes
