// The LEON2 bench guest of the online feedback law Theta (thesis Table 6.6): reads a problem
// set-up, a sensitivity catalog (streaming decoder, gnc/feedback_law/catalog.hpp) and parameter
// samples on stdin, runs one Theta update per sample and writes the results on stdout.
// Instruction counting (scripts/leon2/plugin): leon2_mark_begin before each update, the
// RealtimeClock passed to Theta closes one interval and opens the next at every clock reading,
// leon2_mark_end after the update; so an update with N clock readings gives N + 1 intervals and
// the host replays their cumulative counts as the clock (libs/runtime/bridge theta_on_guest).
// Input (big-endian, gnc::wire packing):
//   u32 magic "GBN1"; u32 setup length + wire::TrackerSetup payload (0: no model, rocket car);
//   f64 target velocity (entry problem, (6.16a)); u64 catalog length + catalog bytes;
//   u32 corrector iterations; u32 options (0: fixed work, 1: as flown); u32 samples; u32 np;
//   samples x np f64.
// Output: u32 magic "GBR1"; u32 status (0 ok, else a message follows: u32 length + text);
//   u32 heap after decoding; u32 samples, then per sample u32 clock readings, i32 iterations,
//   u8 valid, u32 nz, nz f64 z; then u32 heap at the end.
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "gnc/entry/time_problem.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/feedback_law/theta.hpp"
#include "gnc/rocket_car/rocket_car.hpp"
#include "gnc/sensitivity/transcription.hpp"
#include "gnc/wire/bytes.hpp"
#include "gnc/wire/guest_messages.hpp"
#include "guest_io.hpp"

namespace {

using leon2::heap_in_use;
using leon2::write_all;

bool read_exact(void* buf, std::size_t n) {
  auto* p = static_cast<std::uint8_t*>(buf);
  while (n > 0) {
    const int got = leon2_read(p, static_cast<int>(n > 65536 ? 65536 : n));
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

std::uint32_t read_u32() {
  std::uint8_t b[4] = {0, 0, 0, 0};
  read_exact(b, 4);
  return gnc::wire::Reader(b, 4).u32();
}

double read_f64() {
  std::uint8_t b[8] = {0};
  read_exact(b, 8);
  return gnc::wire::Reader(b, 8).f64();
}

int fail(std::uint32_t code, const std::string& what) {
  std::vector<std::uint8_t> out;
  gnc::wire::Writer w(out);
  w.u32(0x47425231u);
  w.u32(code);
  w.u32(static_cast<std::uint32_t>(what.size()));
  for (char c : what) w.u8(static_cast<std::uint8_t>(c));
  write_all(out);
  return static_cast<int>(code);
}

struct CatalogStream {
  std::uint64_t left = 0;
};

std::size_t read_catalog(void* context, std::uint8_t* buffer, std::size_t n) {
  auto* s = static_cast<CatalogStream*>(context);
  const std::size_t k = s->left < n ? static_cast<std::size_t>(s->left) : n;
  if (k == 0 || !read_exact(buffer, k)) return 0;
  s->left -= k;
  return k;
}

// The clock of the instruction counting: each reading ends one interval and starts the next.
double marker_clock(void* context) {
  leon2_mark_end();
  leon2_mark_begin();
  return static_cast<double>(++*static_cast<std::uint32_t*>(context));
}

bool starts_with(const std::string& s, const char* prefix) { return s.compare(0, std::strlen(prefix), prefix) == 0; }

}  // namespace

int main() {
  if (read_u32() != 0x47424E31u) return fail(1, "input does not start with GBN1");
  std::vector<std::uint8_t> setup_bytes(read_u32());
  if (!read_exact(setup_bytes.data(), setup_bytes.size())) return fail(2, "input ends in the set-up");
  const double target_velocity = read_f64();
  std::uint8_t lb[8];
  if (!read_exact(lb, 8)) return fail(2, "input ends before the catalog");
  CatalogStream cs;
  for (int i = 0; i < 8; ++i) cs.left = cs.left << 8 | lb[i];
  static gnc::feedback_law::Catalog catalog;
  const gnc::feedback_law::DecodeResult d = gnc::feedback_law::decode_stream(&read_catalog, &cs, catalog);
  if (!d.ok()) return fail(3, "catalog: " + d.message);
  const std::uint32_t heap_decoded = heap_in_use();

  std::unique_ptr<gnc::sensitivity::ConstraintFunction> g;
  static gnc::entry::Model model;
  if (starts_with(catalog.problem, "rocket_car/")) {
    g = std::make_unique<gnc::sensitivity::Transcription<gnc::rocket_car::RocketCar>>(gnc::rocket_car::RocketCar{},
                                                                                       catalog.layout);
  } else if (starts_with(catalog.problem, "mars_entry/time/")) {
    gnc::wire::TrackerSetup s;
    if (!gnc::wire::decode(setup_bytes, s)) return fail(4, "malformed set-up (the entry problem's model)");
    model.planet = s.planet;
    model.vehicle = s.vehicle;
    if (!model.atmosphere.fit(s.altitude_m, s.density_kgm3, s.sound_speed_mps)) return fail(4, "bad atmosphere table");
    if (!model.aero.fit(s.mach, s.cd, s.cl)) return fail(4, "bad aerodynamic table");
    gnc::entry::ProblemConfig config;
    config.target_velocity = target_velocity;  // v_target of (6.16a), as nodes::make_entry_problem
    static gnc::entry::TimeProblem problem(model, config);
    g = std::make_unique<gnc::sensitivity::Transcription<gnc::entry::TimeProblem>>(problem, catalog.layout);
  } else {
    return fail(5, "no guest support for the catalog's problem '" + catalog.problem + "'");
  }

  // As gnc bench guidance: fixed work (tolerance 0, contraction and defect criteria off, fixed
  // iterations) or as flown (the trajectory update's options, ThetaOptions{}).
  gnc::feedback_law::ThetaOptions options;
  const int iterations = static_cast<int>(read_u32());
  if (read_u32() == 0) {
    options.realtime.tolerance = 0.0;
    options.realtime.check_contraction = false;
    options.realtime.check_defects = false;
    options.realtime.max_iterations = iterations + 1;
  }
  const std::uint32_t samples = read_u32();
  const std::uint32_t np = read_u32();
  if (static_cast<int>(np) != catalog.np) return fail(6, "samples do not have the catalog's parameter count");
  gnc::feedback_law::Theta theta(catalog, *g, options);

  std::vector<std::uint8_t> out;
  gnc::wire::Writer w(out);
  w.u32(0x47425231u);
  w.u32(0);
  w.u32(heap_decoded);
  w.u32(samples);
  Eigen::VectorXd p(np);
  for (std::uint32_t k = 0; k < samples; ++k) {
    for (std::uint32_t j = 0; j < np; ++j) p[j] = read_f64();
    std::uint32_t readings = 0;
    leon2_mark_begin();
    const gnc::feedback_law::ThetaResult& r = theta.update(p, gnc::sensitivity::RealtimeClock{&marker_clock, &readings});
    leon2_mark_end();
    w.u32(readings);
    w.i32(r.iterations);
    w.u8(r.valid ? 1 : 0);
    w.u32(static_cast<std::uint32_t>(r.z().size()));
    for (Eigen::Index i = 0; i < r.z().size(); ++i) w.f64(r.z()[i]);
  }
  w.u32(heap_in_use());
  write_all(out);
  return 0;
}
