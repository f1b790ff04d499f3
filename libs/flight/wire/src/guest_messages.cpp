#include "gnc/wire/guest_messages.hpp"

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

template <class IO, class N>
void nav_fields(IO& io, N& n) {
  io.u32(n.tick);
  for (auto* d : {&n.time_s, &n.altitude_m, &n.longitude_rad, &n.latitude_rad, &n.velocity_mps, &n.flight_path_rad,
                  &n.heading_rad, &n.bank_rad, &n.energy_jkg, &n.drag_mps2, &n.lift_mps2, &n.lift_factor,
                  &n.drag_factor, &n.mass_factor, &n.lift_factor_var, &n.drag_factor_var, &n.mass_factor_var})
    io.f64(*d);
}

template <class IO, class C>
void command_fields(IO& io, C& c) {
  io.u32(c.tick);
  for (auto* d : {&c.time_s, &c.bank_cmd_rad, &c.lod_cmd, &c.drag_ref_mps2, &c.drag_error_mps2}) io.f64(*d);
  io.u32(c.ref_seq);
  io.i32(c.reversals);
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

template <class IO, class R>
void reference_fields(IO& io, R& r) {
  io.u32(r.seq);
  io.u32(r.computed_tick);
  io.u32(r.valid_from_tick);
  io.b(r.valid);
  io.i32(r.iterations);
  for (auto* a : {&r.energy_jkg, &r.drag_mps2, &r.lod_vertical, &r.altitude_m, &r.velocity_mps, &r.flight_path_rad})
    io.f64s(*a);
}

// Every field of a ReferenceTrajectory (the UpdateReply: the host publishes it as the
// trajectory-update node would). The reason is written as u16 length + bytes.
template <class IO, class R>
void full_reference_fields(IO& io, R& r) {
  reference_fields(io, r);
  std::uint8_t source = static_cast<std::uint8_t>(r.source);
  io.u8(source);
  r.source = static_cast<msg::ReferenceSource>(source);
  for (auto* a : {&r.time_s, &r.longitude_rad, &r.latitude_rad, &r.heading_rad, &r.bank_rad}) io.f64s(*a);
  io.text(r.reason);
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
  for (auto* b : {&s.keep_reference_crossrange, &s.activate_bounds, &s.partial_steps}) io.b(*b);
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
    nav_fields(io, m.nav);
  });
}
std::vector<std::uint8_t> encode(const StepReply& m) {
  return put([&](Put& io) {
    command_fields(io, m.command);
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
    nav_fields(io, m.nav);
  });
}
bool decode(const std::vector<std::uint8_t>& p, StepReply& m) {
  return get(p, [&](Get& io) {
    command_fields(io, m.command);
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
    nav_fields(io, m.nav);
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
    nav_fields(io, m.nav);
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

}  // namespace gnc::wire
