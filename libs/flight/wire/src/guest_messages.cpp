#include "gnc/wire/guest_messages.hpp"

#include <cstring>
#include <type_traits>

#include "gnc/msg/fields.hpp"
#include "gnc/wire/bytes.hpp"
#include "gnc/wire/frame.hpp"

namespace gnc::wire {

namespace {

// One field list per message, used for both directions (IO is Writer or Reader).
struct Put {
  Writer& w;
  void u8(std::uint8_t v) { w.u8(v); }
  void u32(std::uint32_t v) { w.u32(v); }
  void i32(std::int32_t v) { w.i32(v); }
  void f64(double v) { w.f64(v); }
  void b(bool v) { w.u8(v ? 1 : 0); }
  void f64s(const std::vector<double>& v) { w.f64s(v); }
  void text(const std::string& t) {
    const std::size_t n = t.size() < 1024 ? t.size() : 1024;  // a verdict, not a log
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i) w.u8(static_cast<std::uint8_t>(t[i]));
  }
};
struct Get {
  Reader& r;
  void u8(std::uint8_t& v) { v = r.u8(); }
  void u32(std::uint32_t& v) { v = r.u32(); }
  void i32(std::int32_t& v) { v = r.i32(); }
  void f64(double& v) { v = r.f64(); }
  void b(bool& v) { v = r.u8() != 0; }
  void f64s(std::vector<double>& v) { r.f64s(v); }
  void text(std::string& t) {
    const std::uint16_t n = r.u16();
    t.clear();
    for (std::uint16_t i = 0; i < n && r.ok(); ++i) t.push_back(static_cast<char>(r.u8()));
  }
};

// A message member by its type: u32, i32, f64, bool as u8, an enum as u8, f64s, text.
template <class IO>
struct ByType {
  IO& io;
  template <class T>
  void operator()(const char*, T& v) {
    using V = std::remove_const_t<T>;
    if constexpr (std::is_enum_v<V>) {
      std::uint8_t n = static_cast<std::uint8_t>(v);
      io.u8(n);
      if constexpr (!std::is_const_v<T>) v = static_cast<V>(n);
    } else if constexpr (std::is_same_v<V, std::uint32_t>) {
      io.u32(v);
    } else if constexpr (std::is_same_v<V, std::int32_t>) {
      io.i32(v);
    } else if constexpr (std::is_same_v<V, double>) {
      io.f64(v);
    } else if constexpr (std::is_same_v<V, bool>) {
      io.b(v);
    } else if constexpr (std::is_same_v<V, std::vector<double>>) {
      io.f64s(v);
    } else {
      static_assert(std::is_same_v<V, std::string>, "a member type the wire has no encoding for");
      io.text(v);
    }
  }
};

// Every member of a message, in the order of its field list (gnc/msg/fields.hpp).
template <class IO, class M>
void all_fields(IO& io, M& m) {
  msg::visit_fields(m, ByType<IO>{io});
}

// The members of a ReferenceTrajectory the guest's tracker reads (what the host sends it).
bool tracker_reads(const char* name) {
  for (const char* f : {"seq", "computed_tick", "valid_from_tick", "valid", "iterations", "energy_jkg", "drag_mps2",
                        "lod_vertical", "altitude_m", "velocity_mps", "flight_path_rad"})
    if (std::strcmp(name, f) == 0) return true;
  return false;
}

template <class IO, class R>
void reference_fields(IO& io, R& r) {
  ByType<IO> put{io};
  msg::visit_fields(r, [&](const char* name, auto& v) {
    if (tracker_reads(name)) put(name, v);
  });
}

// Every member of a ReferenceTrajectory (the UpdateReply: the host publishes it as the
// trajectory-update node would): those the tracker reads, then the others.
template <class IO, class R>
void full_reference_fields(IO& io, R& r) {
  reference_fields(io, r);
  ByType<IO> put{io};
  msg::visit_fields(r, [&](const char* name, auto& v) {
    if (!tracker_reads(name)) put(name, v);
  });
}

template <class IO, class S>
void setup_fields(IO& io, S& s) {
  auto& c = s.config;
  for (auto* d : {&c.omega_per_jkg, &c.damping, &c.integral_pole_ratio, &c.altitude_window_m, &c.bank_min_rad,
                  &c.bank_max_rad, &c.engage_drag_mps2, &c.blend.full_fraction, &c.blend.start_fraction,
                  &c.deadband.width_high_rad, &c.deadband.width_low_rad,
                  &c.deadband.velocity_high_mps, &c.deadband.velocity_low_mps, &c.target_longitude_rad,
                  &c.target_latitude_rad, &c.max_time_frequency_rad_s, &c.feedback_limit})
    io.f64(*d);
  io.b(c.law_uses_sensed_drag);
  io.b(c.relative_error);
  auto& p = s.planet;
  for (auto* d : {&p.radius, &p.mu, &p.omega, &p.j2}) io.f64(*d);
  io.b(p.rotation);
  io.b(p.j2_on);
  auto& v = s.vehicle;
  for (auto* d : {&v.mass, &v.diameter, &v.nose_radius, &v.area}) io.f64(*d);
  for (auto* a : {&s.altitude_m, &s.density_kgm3, &s.sound_speed_mps, &s.mach, &s.cd, &s.cl}) io.f64s(*a);
  io.u32(s.every_ticks);
}

template <class IO, class S>
void update_setup_fields(IO& io, S& s) {
  for (auto* d : {&s.target_velocity_mps, &s.target_altitude_m, &s.target_longitude_rad, &s.target_latitude_rad,
                  &s.nominal_mass_kg})
    io.f64(*d);
  io.u32(s.period_ticks);
  io.u32(s.latency_ticks);
  std::uint8_t src = static_cast<std::uint8_t>(s.catalog_source);
  io.u8(src);
  s.catalog_source = static_cast<CatalogSource>(src);
  io.u32(s.catalog_address);
  io.u32(s.catalog_bytes);
  io.f64s(s.p0);
  for (auto* b : {&s.keep_reference_crossrange, &s.activate_bounds, &s.partial_steps, &s.planet_rotation, &s.planet_j2})
    io.b(*b);
}

template <class IO, class S>
void predictor_setup_fields(IO& io, S& s) {
  std::uint8_t role = static_cast<std::uint8_t>(s.role);
  io.u8(role);
  s.role = static_cast<PredictorRole>(role);
  io.b(s.planet_rotation);
  io.b(s.planet_j2);
  auto& a = s.attitude;
  for (auto* d : {&s.stop_energy_jkg, &s.step_s, &s.ratio_height_m, &a.kp, &a.ki, &a.kd, &a.max_rate, &a.max_accel})
    io.f64(*d);
  io.b(a.through_lift_up);
  for (auto* d : {&s.entry_longitude_rad, &s.entry_latitude_rad, &s.target_longitude_rad, &s.target_latitude_rad,
                  &s.target_altitude_m, &s.max_time_s, &s.altitude_floor_m, &s.nominal_altitude_m,
                  &s.nominal_longitude_rad, &s.nominal_latitude_rad, &s.nominal_velocity_mps,
                  &s.nominal_flight_path_rad, &s.nominal_heading_rad, &s.nominal_bank_rad, &s.factor_gain})
    io.f64(*d);
  io.u32(s.max_iterations);
  io.f64(s.tolerance_km);
  io.f64(s.altitude_weight);
  io.u32(s.period_ticks);
  io.u32(s.latency_ticks);
}

template <class IO, class G>
void counts_fields(IO& io, G& g) {
  for (auto* u : {&g.frames, &g.bad_crc, &g.bad_length, &g.malformed, &g.heap_bytes}) io.u32(*u);
}

template <class F>
std::vector<std::uint8_t> put(F fields) {
  std::vector<std::uint8_t> out;
  Writer w(out);
  Put io{w};
  fields(io);
  return out;
}

template <class F>
bool get(const std::vector<std::uint8_t>& p, F fields) {
  Reader r(p.data(), p.size());
  Get io{r};
  fields(io);
  return r.done();
}

}  // namespace

models::Planet entry_problem_planet(const models::Planet& tracker_planet, const UpdateSetup& u) {
  models::Planet p = tracker_planet;
  p.rotation = u.planet_rotation;
  p.j2_on = u.planet_j2;
  return p;
}

const char* update_status_text(UpdateStatus s) {
  switch (s) {
    case UpdateStatus::Ok: return "ok";
    case UpdateStatus::Malformed: return "malformed update set-up";
    case UpdateStatus::NoTracker: return "update set-up before the tracker set-up";
    case UpdateStatus::BadCatalog: return "catalog rejected";
    case UpdateStatus::WrongProblem: return "catalog not of the entry problem";
    case UpdateStatus::BadSetup: return "update set-up rejected";
  }
  return "unknown update status";
}

const char* setup_status_text(SetupStatus s) {
  switch (s) {
    case SetupStatus::Ok: return "ok";
    case SetupStatus::Malformed: return "malformed set-up message";
    case SetupStatus::BadAtmosphere: return "atmosphere table rejected";
    case SetupStatus::BadAero: return "aerodynamic table rejected";
    case SetupStatus::BadConfig: return "drag-tracker configuration rejected";
  }
  return "unknown set-up status";
}

std::vector<std::uint8_t> encode(const Ready& m) {
  return put([&](Put& io) { io.u32(m.protocol); io.u32(m.heap_bytes); });
}
std::vector<std::uint8_t> encode(const TrackerSetup& m) {
  return put([&](Put& io) { setup_fields(io, m); });
}
std::vector<std::uint8_t> encode(const SetupAck& m) {
  return put([&](Put& io) { io.u8(static_cast<std::uint8_t>(m.status)); io.u32(m.heap_bytes); });
}
std::vector<std::uint8_t> encode(const msg::ReferenceTrajectory& m) {
  return put([&](Put& io) { reference_fields(io, m); });
}
std::vector<std::uint8_t> encode(const StepRequest& m) {
  return put([&](Put& io) {
    io.u32(m.tick);
    io.f64(m.time_s);
    io.u32(m.refs_published);
    all_fields(io, m.nav);
  });
}
std::vector<std::uint8_t> encode(const StepReply& m) {
  return put([&](Put& io) {
    all_fields(io, m.command);
    counts_fields(io, m.counts);
  });
}
std::vector<std::uint8_t> encode(const Fault& m) {
  std::vector<std::uint8_t> out;
  Writer w(out);
  w.u8(m.code);
  const std::size_t n = m.text.size() < 1024 ? m.text.size() : 1024;  // a message, not a log
  w.u16(static_cast<std::uint16_t>(n));
  out.insert(out.end(), m.text.begin(), m.text.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

bool decode(const std::vector<std::uint8_t>& p, Ready& m) {
  return get(p, [&](Get& io) { io.u32(m.protocol); io.u32(m.heap_bytes); });
}
bool decode(const std::vector<std::uint8_t>& p, TrackerSetup& m) {
  return get(p, [&](Get& io) { setup_fields(io, m); });
}
bool decode(const std::vector<std::uint8_t>& p, SetupAck& m) {
  std::uint8_t s = 0;
  const bool ok = get(p, [&](Get& io) { io.u8(s); io.u32(m.heap_bytes); });
  m.status = static_cast<SetupStatus>(s);
  return ok && s <= static_cast<std::uint8_t>(SetupStatus::BadConfig);
}
bool decode(const std::vector<std::uint8_t>& p, msg::ReferenceTrajectory& m) {
  m.source = msg::ReferenceSource::Fixed;
  return get(p, [&](Get& io) { reference_fields(io, m); });
}
bool decode(const std::vector<std::uint8_t>& p, StepRequest& m) {
  return get(p, [&](Get& io) {
    io.u32(m.tick);
    io.f64(m.time_s);
    io.u32(m.refs_published);
    all_fields(io, m.nav);
  });
}
bool decode(const std::vector<std::uint8_t>& p, StepReply& m) {
  return get(p, [&](Get& io) {
    all_fields(io, m.command);
    counts_fields(io, m.counts);
  });
}
bool decode(const std::vector<std::uint8_t>& p, Fault& m) {
  Reader r(p.data(), p.size());
  m.code = r.u8();
  const std::uint16_t n = r.u16();
  if (!r.ok() || p.size() != 3u + n) return false;
  m.text.assign(p.begin() + 3, p.end());
  return true;
}

std::vector<std::uint8_t> encode(const UpdateSetup& m) {
  UpdateSetup c = m;
  return put([&](Put& io) { update_setup_fields(io, c); });
}
std::vector<std::uint8_t> encode(const UpdateAck& m) {
  return put([&](Put& io) {
    io.u8(static_cast<std::uint8_t>(m.status));
    io.u32(m.heap_bytes);
    io.u32(m.references);
    io.text(m.text);
  });
}
std::vector<std::uint8_t> encode(const UpdateRequest& m) {
  return put([&](Put& io) {
    io.u32(m.tick);
    all_fields(io, m.nav);
  });
}
std::vector<std::uint8_t> encode(const UpdateReply& m) {
  msg::ReferenceTrajectory r = m.reference;
  return put([&](Put& io) {
    full_reference_fields(io, r);
    counts_fields(io, m.counts);
  });
}
std::vector<std::uint8_t> encode(const DropReference& m) {
  return put([&](Put& io) { io.u32(m.seq); });
}

bool decode(const std::vector<std::uint8_t>& p, UpdateSetup& m) {
  const bool ok = get(p, [&](Get& io) { update_setup_fields(io, m); });
  return ok && static_cast<std::uint8_t>(m.catalog_source) <= static_cast<std::uint8_t>(CatalogSource::Memory);
}
bool decode(const std::vector<std::uint8_t>& p, UpdateAck& m) {
  std::uint8_t s = 0;
  const bool ok = get(p, [&](Get& io) {
    io.u8(s);
    io.u32(m.heap_bytes);
    io.u32(m.references);
    io.text(m.text);
  });
  m.status = static_cast<UpdateStatus>(s);
  return ok && s <= static_cast<std::uint8_t>(UpdateStatus::BadSetup);
}
bool decode(const std::vector<std::uint8_t>& p, UpdateRequest& m) {
  return get(p, [&](Get& io) {
    io.u32(m.tick);
    all_fields(io, m.nav);
  });
}
bool decode(const std::vector<std::uint8_t>& p, UpdateReply& m) {
  const bool ok = get(p, [&](Get& io) {
    full_reference_fields(io, m.reference);
    counts_fields(io, m.counts);
  });
  return ok && static_cast<std::uint8_t>(m.reference.source) <= static_cast<std::uint8_t>(msg::ReferenceSource::Sensitivity);
}
bool decode(const std::vector<std::uint8_t>& p, DropReference& m) {
  return get(p, [&](Get& io) { io.u32(m.seq); });
}
std::vector<std::uint8_t> encode(const PredictorSetup& m) {
  PredictorSetup c = m;
  return put([&](Put& io) { predictor_setup_fields(io, c); });
}
bool decode(const std::vector<std::uint8_t>& p, PredictorSetup& m) {
  const bool ok = get(p, [&](Get& io) { predictor_setup_fields(io, m); });
  return ok && static_cast<std::uint8_t>(m.role) <= static_cast<std::uint8_t>(PredictorRole::Fallback);
}

template <class M>
std::vector<std::uint8_t> frame_of(MsgType t, const M& m) {
  return encode_frame(static_cast<std::uint8_t>(t), encode(m));
}
template std::vector<std::uint8_t> frame_of(MsgType, const Ready&);
template std::vector<std::uint8_t> frame_of(MsgType, const TrackerSetup&);
template std::vector<std::uint8_t> frame_of(MsgType, const SetupAck&);
template std::vector<std::uint8_t> frame_of(MsgType, const msg::ReferenceTrajectory&);
template std::vector<std::uint8_t> frame_of(MsgType, const StepRequest&);
template std::vector<std::uint8_t> frame_of(MsgType, const StepReply&);
template std::vector<std::uint8_t> frame_of(MsgType, const Fault&);
template std::vector<std::uint8_t> frame_of(MsgType, const UpdateSetup&);
template std::vector<std::uint8_t> frame_of(MsgType, const UpdateAck&);
template std::vector<std::uint8_t> frame_of(MsgType, const UpdateRequest&);
template std::vector<std::uint8_t> frame_of(MsgType, const UpdateReply&);
template std::vector<std::uint8_t> frame_of(MsgType, const DropReference&);
template std::vector<std::uint8_t> frame_of(MsgType, const PredictorSetup&);

}  // namespace gnc::wire
