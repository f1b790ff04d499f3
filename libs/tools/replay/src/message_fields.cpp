#include "gnc/replay/message_fields.hpp"

namespace gnc::replay {

namespace {

class Out {
 public:
  explicit Out(std::vector<Field>& f) : f_(f) {}
  void num(const char* name, double v) { f_.push_back({name, v, {}, false}); }
  void text(const char* name, const std::string& v) { f_.push_back({name, 0.0, v, true}); }
  void vec(const char* name, const std::vector<double>& v) {
    f_.push_back({std::string(name) + ".size", static_cast<double>(v.size()), {}, false});
    for (std::size_t i = 0; i < v.size(); ++i) f_.push_back({std::string(name) + "[" + std::to_string(i) + "]", v[i], {}, false});
  }

 private:
  std::vector<Field>& f_;
};

void add(Out& o, const msg::Tick& m) {
  o.num("tick", m.tick);
  o.num("time_s", m.time_s);
  o.num("refs_published", m.refs_published);
  o.num("final", m.final);
}

void add(Out& o, const msg::TruthState& m) {
  o.num("tick", m.tick);
  o.num("time_s", m.time_s);
  o.num("altitude_m", m.altitude_m);
  o.num("longitude_rad", m.longitude_rad);
  o.num("latitude_rad", m.latitude_rad);
  o.num("velocity_mps", m.velocity_mps);
  o.num("flight_path_rad", m.flight_path_rad);
  o.num("heading_rad", m.heading_rad);
  o.num("bank_rad", m.bank_rad);
  o.num("bank_rate_rps", m.bank_rate_rps);
  o.num("bank_cmd_rad", m.bank_cmd_rad);
  o.num("mass_kg", m.mass_kg);
  o.num("drag_mps2", m.drag_mps2);
  o.num("lift_mps2", m.lift_mps2);
  o.num("energy_jkg", m.energy_jkg);
  o.num("heat_flux_wm2", m.heat_flux_wm2);
  o.num("dynamic_pressure_pa", m.dynamic_pressure_pa);
  o.num("load_factor_g", m.load_factor_g);
  o.num("density_kgm3", m.density_kgm3);
  o.num("mach", m.mach);
}

void add(Out& o, const msg::ImuSample& m) {
  o.num("tick", m.tick);
  o.num("time_s", m.time_s);
  o.num("drag_mps2", m.drag_mps2);
  o.num("lift_mps2", m.lift_mps2);
}

void add(Out& o, const msg::NavEstimate& m) {
  o.num("tick", m.tick);
  o.num("time_s", m.time_s);
  o.num("altitude_m", m.altitude_m);
  o.num("longitude_rad", m.longitude_rad);
  o.num("latitude_rad", m.latitude_rad);
  o.num("velocity_mps", m.velocity_mps);
  o.num("flight_path_rad", m.flight_path_rad);
  o.num("heading_rad", m.heading_rad);
  o.num("bank_rad", m.bank_rad);
  o.num("energy_jkg", m.energy_jkg);
  o.num("drag_mps2", m.drag_mps2);
  o.num("lift_mps2", m.lift_mps2);
  o.num("lift_factor", m.lift_factor);
  o.num("drag_factor", m.drag_factor);
  o.num("mass_factor", m.mass_factor);
  o.num("lift_factor_var", m.lift_factor_var);
  o.num("drag_factor_var", m.drag_factor_var);
  o.num("mass_factor_var", m.mass_factor_var);
}

void add(Out& o, const msg::ReferenceTrajectory& m) {
  o.num("seq", m.seq);
  o.num("computed_tick", m.computed_tick);
  o.num("valid_from_tick", m.valid_from_tick);
  o.num("valid", m.valid);
  o.num("source", static_cast<double>(m.source));
  o.text("reason", m.reason);
  o.num("iterations", m.iterations);
  o.vec("energy_jkg", m.energy_jkg);
  o.vec("drag_mps2", m.drag_mps2);
  o.vec("lod_vertical", m.lod_vertical);
  o.vec("time_s", m.time_s);
  o.vec("altitude_m", m.altitude_m);
  o.vec("longitude_rad", m.longitude_rad);
  o.vec("latitude_rad", m.latitude_rad);
  o.vec("velocity_mps", m.velocity_mps);
  o.vec("flight_path_rad", m.flight_path_rad);
  o.vec("heading_rad", m.heading_rad);
  o.vec("bank_rad", m.bank_rad);
}

void add(Out& o, const msg::BankCommand& m) {
  o.num("tick", m.tick);
  o.num("time_s", m.time_s);
  o.num("bank_cmd_rad", m.bank_cmd_rad);
  o.num("lod_cmd", m.lod_cmd);
  o.num("drag_ref_mps2", m.drag_ref_mps2);
  o.num("drag_error_mps2", m.drag_error_mps2);
  o.num("ref_seq", m.ref_seq);
  o.num("reversals", m.reversals);
}

void add(Out& o, const msg::NodeStatus& m) {
  o.num("node", static_cast<double>(m.node));
  o.num("state", static_cast<double>(m.state));
  o.num("tick", m.tick);
  o.num("refs_published", m.refs_published);
  o.text("message", m.message);
}

void add(Out& o, const msg::RunResult& m) {
  o.num("status", static_cast<double>(m.status));
  o.text("message", m.message);
  o.num("ticks", m.ticks);
  o.num("time_s", m.time_s);
  o.num("altitude_m", m.altitude_m);
  o.num("longitude_rad", m.longitude_rad);
  o.num("latitude_rad", m.latitude_rad);
  o.num("velocity_mps", m.velocity_mps);
  o.num("dynamic_pressure_pa", m.dynamic_pressure_pa);
}

}  // namespace

std::vector<Field> fields_of(const msg::Message& m) {
  std::vector<Field> f;
  Out o(f);
  std::visit([&o](const auto& v) { add(o, v); }, m);
  return f;
}

std::int64_t tick_group(const msg::Message& m) {
  struct Visitor {
    std::int64_t operator()(const msg::Tick& v) const { return v.tick; }
    std::int64_t operator()(const msg::TruthState& v) const { return v.tick; }
    std::int64_t operator()(const msg::ImuSample& v) const { return v.tick; }
    std::int64_t operator()(const msg::NavEstimate& v) const { return v.tick; }
    std::int64_t operator()(const msg::ReferenceTrajectory& v) const { return v.computed_tick; }
    std::int64_t operator()(const msg::BankCommand& v) const { return v.tick; }
    std::int64_t operator()(const msg::NodeStatus& v) const {
      const bool startup = v.state == msg::NodeState::Starting || v.state == msg::NodeState::Ready;
      return startup ? kStartGroup : v.tick;
    }
    std::int64_t operator()(const msg::RunResult&) const { return kEndGroup; }
  };
  return std::visit(Visitor{}, m);
}

}  // namespace gnc::replay
