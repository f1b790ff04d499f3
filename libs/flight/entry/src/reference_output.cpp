#include "gnc/entry/reference_output.hpp"

#include <cmath>

#include "gnc/models/energy.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry {

msg::ReferenceTrajectory reference_from_solution(const TimeProblem& pb, const sensitivity::Layout& L,
                                                 const Eigen::VectorXd& z, const Eigen::VectorXd& p, double t0) {
  const sensitivity::Transcription<TimeProblem> tr(pb, L);
  const Eigen::MatrixXd X = tr.integrated_states(z, p);
  const double td = tr.duration(z, p);
  const PerturbedModel<double> m = perturbed_model(pb.model(), p[kDL], p[kDD], p[kDM]);
  const models::Vector3<double> calm = models::Vector3<double>::Zero();
  msg::ReferenceTrajectory r;
  const int n = L.lu();
  for (auto* v : {&r.energy_jkg, &r.drag_mps2, &r.lod_vertical, &r.time_s, &r.altitude_m, &r.longitude_rad,
                  &r.latitude_rad, &r.velocity_mps, &r.flight_path_rad, &r.heading_rad, &r.bank_rad})
    v->resize(n);
  for (int i = 0; i < n; ++i) {
    models::StateVector<double> s = X.row(i).head<6>().transpose();
    const models::AeroState<double> a = models::aero_state(m, s, calm);
    const double sigma = X(i, kXSigma);
    r.time_s[i] = t0 + td * L.tau[i];
    r.energy_jkg[i] = models::specific_energy(pb.model().planet, s[kXH], s[kXV]);  // (2.20)
    r.drag_mps2[i] = a.drag;
    r.lod_vertical[i] = a.lift / a.drag * std::cos(sigma);
    r.altitude_m[i] = s[kXH];
    r.longitude_rad[i] = s[kXLon];
    r.latitude_rad[i] = s[kXLat];
    r.velocity_mps[i] = s[kXV];
    r.flight_path_rad[i] = s[kXGamma];
    r.heading_rad[i] = s[kXChi];
    r.bank_rad[i] = sigma;
  }
  return r;
}

}  // namespace gnc::entry
