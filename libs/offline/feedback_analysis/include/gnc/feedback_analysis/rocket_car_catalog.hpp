// A complete small sensitivity catalog (Algorithm 2) for the rocket car (thesis Problem 5.19):
// the nominal solution, references at every `stride`-th grid point tau(i) of the nominal, each
// the sub-problem started from the nominal state with the remaining duration, i.e.
// p0(i) = (e, c_D, r(tau(i)), v(tau(i)), r_f, v_f, t_d (1 - tau(i))) (5.64); T_dense = the
// nominal grid points up to the last reference interval. Test problem for Theta, the
// benchmark and the correction-space analysis.
#pragma once

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/rocket_car/rocket_car.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::feedback_analysis {

struct RocketCarCatalogOptions {
  int grid_points = 41;  // lu of the nominal and of every sub-problem
  int arcs = 8;          // multiple shooting arcs
  int stride = 4;        // grid points between references
  int references = 6;    // l_p
  bool with_nominal = true;  // store the nominal solution (Catalog::nominal_*)
};

feedback_law::Catalog rocket_car_catalog(const RocketCarCatalogOptions& options = {});

// G(z, p) of the catalog's sub-problems.
sensitivity::Transcription<rocket_car::RocketCar> rocket_car_constraints(const feedback_law::Catalog& catalog);

}  // namespace gnc::feedback_analysis
