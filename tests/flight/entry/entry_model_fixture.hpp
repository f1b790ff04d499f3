// The guidance model of the nominal scenario (builtin nominal atmosphere, representative aero
// table, Table 2.1 vehicle, non-rotating central-gravity planet) for the entry tests.
#pragma once

#include "gnc/entry/time_problem.hpp"
#include "gnc/models/atmosphere_model.hpp"

namespace entry_test {

inline const gnc::entry::Model& model() {
  static const gnc::entry::Model m = gnc::models::make_entry_model(
      gnc::models::Planet::guidance(), gnc::models::Vehicle{},
      gnc::models::make_atmosphere(gnc::models::AtmosphereVariant::Nominal), gnc::models::AeroTable::representative());
  return m;
}

inline gnc::entry::TimeProblem time_problem() { return gnc::entry::TimeProblem(model(), gnc::entry::ProblemConfig{}); }

}  // namespace entry_test
