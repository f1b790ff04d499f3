#include "gnc/guidance_guest/guest_tracker.hpp"

#include <algorithm>


namespace gnc::guidance_guest {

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
  every_ticks_ = s.every_ticks;
  references_.clear();
  active_seq_ = 0;
  held_ = msg::BankCommand{};
  ack(wire::SetupStatus::Ok);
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

}  // namespace gnc::guidance_guest
