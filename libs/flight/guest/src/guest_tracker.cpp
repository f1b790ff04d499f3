#include "gnc/guest/guest_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace gnc::guest {

using wire::MsgType;

std::vector<std::uint8_t> GuestTracker::ready_frame() const {
  return wire::frame_of(MsgType::Ready, wire::Ready{wire::kProtocolVersion, heap()});
}

wire::GuestCounts GuestTracker::counts() const {
  const wire::DecoderCounts& d = decoder_.counts();
  return {d.frames, d.bad_crc, d.bad_length, malformed_, heap()};
}

void GuestTracker::receive(const std::uint8_t* p, std::size_t n, std::vector<std::uint8_t>& out) {
  decoder_.push(p, n);
  while (decoder_.next(frame_)) on_frame(frame_, out);
}

void GuestTracker::fault(std::uint8_t code, const char* text, std::vector<std::uint8_t>& out) const {
  const std::vector<std::uint8_t> f = wire::frame_of(MsgType::Fault, wire::Fault{code, text});
  out.insert(out.end(), f.begin(), f.end());
}

void GuestTracker::on_frame(const wire::Frame& f, std::vector<std::uint8_t>& out) {
  switch (static_cast<MsgType>(f.type)) {
    case MsgType::Setup: {
      wire::TrackerSetup s;
      if (!wire::decode(f.payload, s)) {
        ++malformed_;
        const auto a = wire::frame_of(MsgType::SetupAck, wire::SetupAck{wire::SetupStatus::Malformed, heap()});
        out.insert(out.end(), a.begin(), a.end());
        return;
      }
      on_setup(s, out);
      return;
    }
    case MsgType::Reference: {
      msg::ReferenceTrajectory r;
      if (!wire::decode(f.payload, r)) {
        ++malformed_;
        return;
      }
      store(std::move(r));
      return;
    }
    case MsgType::StepRequest: {
      wire::StepRequest q;
      if (!wire::decode(f.payload, q)) {
        ++malformed_;  // dropped: the host times out or repeats
        return;
      }
      if (!tracker_) {
        fault(1, "step request before the tracker set-up", out);
        return;
      }
      const wire::StepReply r{step(q), counts()};
      const auto b = wire::frame_of(MsgType::StepReply, r);
      out.insert(out.end(), b.begin(), b.end());
      return;
    }
    case MsgType::UpdateSetup: {
      wire::UpdateSetup s;
      if (!wire::decode(f.payload, s)) {
        ++malformed_;
        const auto a = wire::frame_of(MsgType::UpdateAck, wire::UpdateAck{wire::UpdateStatus::Malformed, heap(), 0, ""});
        out.insert(out.end(), a.begin(), a.end());
        return;
      }
      on_update_setup(s, out);
      return;
    }
    case MsgType::PredictorSetup: {
      wire::PredictorSetup s;
      if (!wire::decode(f.payload, s)) {
        ++malformed_;
        const auto a = wire::frame_of(MsgType::UpdateAck, wire::UpdateAck{wire::UpdateStatus::Malformed, heap(), 0, ""});
        out.insert(out.end(), a.begin(), a.end());
        return;
      }
      on_predictor_setup(s, out);
      return;
    }
    case MsgType::UpdateRequest: {
      wire::UpdateRequest q;
      if (!wire::decode(f.payload, q)) {
        ++malformed_;  // dropped: the host times out
        return;
      }
      on_update(q, out);
      return;
    }
    case MsgType::DropReference: {
      wire::DropReference d;
      if (!wire::decode(f.payload, d)) {
        ++malformed_;
        return;
      }
      for (msg::ReferenceTrajectory& r : references_)
        if (r.seq == d.seq) r.valid = false;  // missed its slot: never flown
      return;
    }
    default:
      ++malformed_;  // a type the guest does not take
      return;
  }
}

void GuestTracker::store(msg::ReferenceTrajectory&& r) {
  auto it = std::lower_bound(references_.begin(), references_.end(), r.seq,
                             [](const msg::ReferenceTrajectory& a, std::uint32_t seq) { return a.seq < seq; });
  if (it != references_.end() && it->seq == r.seq)
    *it = std::move(r);  // a repeated seq replaces (as std::map::operator[] in the host node)
  else
    references_.insert(it, std::move(r));
}

void GuestTracker::on_setup(const wire::TrackerSetup& s, std::vector<std::uint8_t>& out) {
  auto ack = [&](wire::SetupStatus st) {
    const auto a = wire::frame_of(MsgType::SetupAck, wire::SetupAck{st, heap()});
    out.insert(out.end(), a.begin(), a.end());
  };
  guidance::GuidanceModel model;
  model.planet = s.planet;
  model.vehicle = s.vehicle;
  if (!model.atmosphere.fit(s.altitude_m, s.density_kgm3, s.sound_speed_mps)) return ack(wire::SetupStatus::BadAtmosphere);
  if (!model.aero.fit(s.mach, s.cd, s.cl)) return ack(wire::SetupStatus::BadAero);
  const char* bad = guidance::check_config(s.config);
  if ((bad && *bad) || s.every_ticks == 0) return ack(wire::SetupStatus::BadConfig);
  tracker_ = std::make_unique<guidance::DragTracker>(s.config, model);
  model_ = model;
  config_ = s.config;
  every_ticks_ = s.every_ticks;
  references_.clear();
  active_seq_ = 0;
  held_ = msg::BankCommand{};
  ack(wire::SetupStatus::Ok);
}

std::size_t GuestTracker::pull_catalog(void* self, std::uint8_t* buffer, std::size_t n) {
  auto& g = *static_cast<GuestTracker*>(self);
  std::size_t done = 0;
  while (done < n && g.catalog_left_ > 0) {
    if (g.chunk_pos_ < g.chunk_.payload.size()) {
      std::size_t k = g.chunk_.payload.size() - g.chunk_pos_;
      if (k > n - done) k = n - done;
      if (k > g.catalog_left_) k = g.catalog_left_;
      std::memcpy(buffer + done, g.chunk_.payload.data() + g.chunk_pos_, k);
      g.chunk_pos_ += k;
      g.catalog_left_ -= static_cast<std::uint32_t>(k);
      done += k;
      continue;
    }
    if (g.decoder_.next(g.chunk_)) {
      g.chunk_pos_ = 0;
      if (g.chunk_.type != static_cast<std::uint8_t>(MsgType::CatalogChunk)) {
        ++g.malformed_;  // not a chunk inside the catalog: the catalog ends short (decoder error)
        g.chunk_.payload.clear();
        g.catalog_left_ = 0;
      }
      continue;
    }
    static std::uint8_t bytes[1024];
    const int got = g.read_link_ ? g.read_link_(bytes, static_cast<int>(sizeof bytes)) : 0;
    if (got <= 0) {
      g.catalog_left_ = 0;  // the link closed inside the catalog
      break;
    }
    g.decoder_.push(bytes, static_cast<std::size_t>(got));
  }
  return done;
}

wire::UpdateAck GuestTracker::load_update(const wire::UpdateSetup& s) {
  wire::UpdateAck ack;
  ack.status = wire::UpdateStatus::BadSetup;
  if (s.period_ticks == 0 || !(s.nominal_mass_kg > 0.0) || s.p0.size() != static_cast<std::size_t>(entry::kNumParams)) {
    ack.text = "period, nominal mass or p0 out of range";
    return ack;
  }
  catalog_ = std::make_unique<feedback_law::Catalog>();
  feedback_law::DecodeResult d;
  if (s.catalog_source == wire::CatalogSource::Memory) {
    d = feedback_law::decode(reinterpret_cast<const std::uint8_t*>(static_cast<std::uintptr_t>(s.catalog_address)),
                             s.catalog_bytes, *catalog_);
  } else {
    catalog_left_ = s.catalog_bytes;
    chunk_.payload.clear();
    chunk_pos_ = 0;
    d = feedback_law::decode_stream(&GuestTracker::pull_catalog, this, *catalog_);
    catalog_left_ = 0;
  }
  ack.heap_bytes = heap();
  if (!d.ok()) {
    ack.status = wire::UpdateStatus::BadCatalog;
    ack.text = d.message;
    catalog_.reset();
    return ack;
  }
  entry::ProblemConfig config;
  config.target_velocity = s.target_velocity_mps;  // v_target of (6.16a), as nodes::make_entry_problem
  guidance::GuidanceModel model = model_;  // the tracker's model on the entry problem's planet
  model.planet = wire::entry_problem_planet(model_.planet, s);
  const entry::TimeProblem problem(model, config);
  const char* bad = trajectory_update::OnlineUpdate::compatible(*catalog_, problem);
  if (*bad) {
    ack.status = wire::UpdateStatus::WrongProblem;
    ack.text = bad;
    catalog_.reset();
    return ack;
  }
  const Eigen::VectorXd& q = catalog_->references.front().data.p0;  // as the native node checks
  for (int j = 0; j < entry::kNumParams; ++j)
    if (!(std::fabs(q[j] - s.p0[j]) <= 1e-9 * (1.0 + std::fabs(s.p0[j])))) {
      ack.status = wire::UpdateStatus::WrongProblem;
      ack.text = std::string("the catalog was prepared for another scenario: its nominal ") + entry::parameter_name(j) +
                 " differs";
      catalog_.reset();
      return ack;
    }
  entry::TerminalTarget target;
  target.h = s.target_altitude_m;
  target.lon = s.target_longitude_rad;
  target.lat = s.target_latitude_rad;
  trajectory_update::OnlineUpdateOptions options;
  options.keep_reference_crossrange = s.keep_reference_crossrange;
  options.activate_bounds = s.activate_bounds;
  options.partial_steps = s.partial_steps;
  update_ = std::make_unique<trajectory_update::OnlineUpdate>(*catalog_, problem, target, s.nominal_mass_kg, options);
  update_period_ = s.period_ticks;
  update_latency_ = s.latency_ticks;
  next_update_tick_ = s.period_ticks;
  refs_made_ = 0;
  ack.status = wire::UpdateStatus::Ok;
  ack.references = static_cast<std::uint32_t>(catalog_->references.size());
  ack.heap_bytes = heap();
  return ack;
}

void GuestTracker::on_update_setup(const wire::UpdateSetup& s, std::vector<std::uint8_t>& out) {
  update_.reset();
  catalog_.reset();
  planner_.reset();
  wire::UpdateAck ack;
  if (!tracker_) {
    ack.status = wire::UpdateStatus::NoTracker;
    ack.heap_bytes = heap();
  } else {
    ack = load_update(s);
  }
  const auto a = wire::frame_of(MsgType::UpdateAck, ack);
  out.insert(out.end(), a.begin(), a.end());
  if (ack.status != wire::UpdateStatus::Ok) return;
  msg::ReferenceTrajectory nominal = update_->nominal();  // seq 1, valid from tick 0 (as the node's start)
  nominal.computed_tick = 0;
  nominal.valid_from_tick = 0;
  reply_reference(std::move(nominal), out);
}

wire::UpdateAck GuestTracker::load_predictor(const wire::PredictorSetup& s) {
  wire::UpdateAck ack;
  ack.status = wire::UpdateStatus::BadSetup;
  const bool fallback = s.role == wire::PredictorRole::Fallback;
  if (fallback && !update_) {
    ack.text = "the fallback's set-up before the update set-up";
    return ack;
  }
  if ((!fallback && s.period_ticks == 0) || !(s.step_s > 0.0) || !(s.ratio_height_m > 0.0) || s.max_iterations == 0) {
    ack.text = "period, step, ratio height or iterations out of range";
    return ack;
  }
  trajectory_update::PredictorConfig c;  // as nodes::predictor_config
  c.model = model_;                       // the tracker's model on the scenario's planet
  c.model.planet.rotation = s.planet_rotation;
  c.model.planet.j2_on = s.planet_j2;
  c.stop_energy_jkg = s.stop_energy_jkg;
  c.step_s = s.step_s;
  c.ratio_height_m = s.ratio_height_m;
  c.attitude = s.attitude;
  c.entry_longitude_rad = s.entry_longitude_rad;
  c.entry_latitude_rad = s.entry_latitude_rad;
  c.target_longitude_rad = s.target_longitude_rad;
  c.target_latitude_rad = s.target_latitude_rad;
  c.target_altitude_m = s.target_altitude_m;
  c.max_time_s = s.max_time_s;
  c.altitude_floor_m = s.altitude_floor_m;
  c.lateral = config_;
  c.nominal_start.altitude_m = s.nominal_altitude_m;
  c.nominal_start.longitude_rad = s.nominal_longitude_rad;
  c.nominal_start.latitude_rad = s.nominal_latitude_rad;
  c.nominal_start.velocity_mps = s.nominal_velocity_mps;
  c.nominal_start.flight_path_rad = s.nominal_flight_path_rad;
  c.nominal_start.heading_rad = s.nominal_heading_rad;
  c.nominal_start.bank_rad = s.nominal_bank_rad;
  const trajectory_update::PredictorCorrectorOptions o{s.factor_gain, static_cast<int>(s.max_iterations),
                                                       s.tolerance_km, s.altitude_weight};
  planner_ = std::make_unique<trajectory_update::PredictorCorrector>(c, o);
  planner_is_fallback_ = fallback;
  if (!fallback) {
    update_period_ = s.period_ticks;
    update_latency_ = s.latency_ticks;
    next_update_tick_ = s.period_ticks;
    refs_made_ = 0;
  }
  ack.status = wire::UpdateStatus::Ok;
  ack.heap_bytes = heap();
  return ack;
}

void GuestTracker::on_predictor_setup(const wire::PredictorSetup& s, std::vector<std::uint8_t>& out) {
  planner_.reset();
  if (s.role == wire::PredictorRole::Planner) {  // the plan is the update: no Theta
    update_.reset();
    catalog_.reset();
  }
  wire::UpdateAck ack;
  if (!tracker_) {
    ack.status = wire::UpdateStatus::NoTracker;
    ack.heap_bytes = heap();
  } else {
    ack = load_predictor(s);
  }
  const auto a = wire::frame_of(MsgType::UpdateAck, ack);
  out.insert(out.end(), a.begin(), a.end());
  if (ack.status != wire::UpdateStatus::Ok) return;
  // As the native node's start: the Planner's first plan is published (seq 1, valid from tick
  // 0); the Fallback's only warm-starts its first re-plan (the catalog nominal is flown).
  msg::ReferenceTrajectory first = planner_->initial().reference;
  if (planner_is_fallback_) return;
  first.computed_tick = 0;
  first.valid_from_tick = 0;
  reply_reference(std::move(first), out);
}

void GuestTracker::reply_reference(msg::ReferenceTrajectory r, std::vector<std::uint8_t>& out) {
  r.seq = ++refs_made_;
  store(msg::ReferenceTrajectory(r));
  const auto b = wire::frame_of(MsgType::UpdateReply, wire::UpdateReply{std::move(r), counts()});
  if (b.empty()) return fault(3, "reference too large for one frame", out);
  out.insert(out.end(), b.begin(), b.end());
}

void GuestTracker::on_update(const wire::UpdateRequest& q, std::vector<std::uint8_t>& out) {
  if (!update_ && !planner_) return fault(4, "update request before the update set-up", out);
  if (q.tick != next_update_tick_ || q.nav.tick != q.tick) return fault(5, "update request off its slot", out);
  next_update_tick_ += update_period_;
  auto answer = [&](msg::ReferenceTrajectory r) {
    r.computed_tick = q.tick;
    r.valid_from_tick = q.tick + update_latency_;
    reply_reference(std::move(r), out);
  };
  if (!update_) return answer(planner_->update(q.nav).reference);  // mode predictor_corrector
  msg::ReferenceTrajectory theta = update_->update(q.nav);
  const bool accepted = theta.valid;
  answer(std::move(theta));
  if (!planner_) return;
  // The hybrid: re-planned on every update (the warm start), answered when Theta rejected.
  trajectory_update::PredictorPlan plan = planner_->update(q.nav);
  if (!accepted) answer(std::move(plan.reference));
}

msg::BankCommand GuestTracker::step(const wire::StepRequest& q) {
  msg::BankCommand c;
  if (q.tick % every_ticks_ != 0) {
    c = held_;
  } else {
    const msg::ReferenceTrajectory* best = nullptr;
    for (const msg::ReferenceTrajectory& r : references_) {
      if (r.seq > q.refs_published) break;  // not yet announced by the clock (determinism)
      if (r.valid && r.valid_from_tick <= q.tick) best = &r;
    }
    if (best && best->seq != active_seq_) {
      tracker_->set_reference(*best);
      active_seq_ = best->seq;
    }
    c = tracker_->step(q.nav);
  }
  c.tick = q.tick;
  c.time_s = q.time_s;
  held_ = c;
  return c;
}

}  // namespace gnc::guest
