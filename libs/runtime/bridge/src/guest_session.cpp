#include "gnc/bridge/guest_session.hpp"

#include <chrono>
#include <fstream>
#include <stdexcept>

namespace gnc::bridge {

using wire::MsgType;

GuestSession::GuestSession(std::unique_ptr<GuestLink> link, double reply_timeout_s, std::uint32_t corrupt_every)
    : link_(std::move(link)), reply_timeout_s_(reply_timeout_s), corrupt_every_(corrupt_every) {
  stats_.link = link_->description();
}

[[noreturn]] void GuestSession::fail(const std::string& what) {
  throw std::runtime_error("LEON2 guest: " + what + " (guest process " + std::to_string(link_->pid()) + " " +
                           link_->process_state() + "; link: " + link_->description() + ")");
}

void GuestSession::handshake(const wire::TrackerSetup& setup) {
  // The guest's Ready first (its UART drops bytes until its receiver is enabled).
  wire::Frame f = receive("the guest's Ready frame");
  wire::Ready ready;
  if (f.type != static_cast<std::uint8_t>(MsgType::Ready) || !wire::decode(f.payload, ready))
    fail("expected the guest's Ready frame, got frame type " + std::to_string(f.type));
  if (ready.protocol != wire::kProtocolVersion)
    fail("guest speaks protocol " + std::to_string(ready.protocol) + ", the bridge " +
         std::to_string(wire::kProtocolVersion) + ": rebuild the guest image");
  stats_.guest_heap_start = ready.heap_bytes;
  send(MsgType::Setup, wire::encode(setup));
  f = receive("the guest's SetupAck");
  wire::SetupAck ack;
  if (f.type != static_cast<std::uint8_t>(MsgType::SetupAck) || !wire::decode(f.payload, ack))
    fail("expected the guest's SetupAck, got frame type " + std::to_string(f.type));
  if (ack.status != wire::SetupStatus::Ok) fail(std::string("guest refused the set-up: ") + wire::setup_status_text(ack.status));
  stats_.guest_heap_setup = ack.heap_bytes;
}

void GuestSession::send(MsgType t, const std::vector<std::uint8_t>& payload) {
  const std::vector<std::uint8_t> frame = wire::encode_frame(static_cast<std::uint8_t>(t), payload);
  if (frame.empty())
    fail("message type " + std::to_string(static_cast<int>(t)) + " of " + std::to_string(payload.size()) +
         " bytes exceeds the frame limit");
  ++stats_.frames_sent;
  if (corrupt_every_ && stats_.frames_sent % corrupt_every_ == 0) {
    std::vector<std::uint8_t> bad = frame;
    if (stats_.corrupt_injected % 2 == 0)
      bad.back() ^= 0x01;  // bad CRC
    else
      bad[3] ^= 0x01;  // the length no longer matches its complement: bad length
    ++stats_.corrupt_injected;
    stats_.bytes_sent += bad.size();
    if (!link_->write(bad)) fail("the link closed while sending");
  }
  stats_.bytes_sent += frame.size();
  if (!link_->write(frame)) fail("the link closed while sending");
}

wire::Frame GuestSession::receive(const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(reply_timeout_s_);
  wire::Frame f;
  std::uint8_t buf[4096];
  for (;;) {
    if (decoder_.next(f)) {
      stats_.host = decoder_.counts();
      if (f.type != static_cast<std::uint8_t>(MsgType::Fault)) return f;
      wire::Fault fault;
      if (wire::decode(f.payload, fault)) fail("guest fault " + std::to_string(fault.code) + ": " + fault.text);
      ++stats_.host_malformed;
      continue;
    }
    stats_.host = decoder_.counts();
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) fail("no answer within " + std::to_string(reply_timeout_s_) + " s while waiting for " + what);
    const int n = link_->read_some(buf, sizeof buf, left);
    if (n < 0) fail("the link closed while waiting for " + what);
    if (n > 0) decoder_.push(buf, static_cast<std::size_t>(n));
  }
}

wire::StepReply GuestSession::step(const wire::StepRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  send(MsgType::StepRequest, wire::encode(q));
  wire::StepReply reply;
  for (;;) {
    const wire::Frame f = receive("the StepReply of tick " + std::to_string(q.tick));
    if (f.type == static_cast<std::uint8_t>(MsgType::StepReply) && wire::decode(f.payload, reply) &&
        reply.command.tick == q.tick)
      break;
    ++stats_.host_malformed;  // not acted on
  }
  const double rt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats_.round_trip_total_s += rt;
  stats_.round_trip_max_s = std::max(stats_.round_trip_max_s, rt);
  last_missed_ = stats_.slot_s > 0.0 && rt > stats_.slot_s;
  stats_.slot_misses += last_missed_ ? 1 : 0;
  ++stats_.steps;
  stats_.guest = reply.counts;
  return reply;
}

msg::ReferenceTrajectory GuestSession::setup_update(const wire::UpdateSetup& u, const std::string& catalog_file,
                                                   double load_timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_.catalog_file = catalog_file;
  stats_.catalog_bytes = u.catalog_bytes;
  stats_.catalog_source = u.catalog_source == wire::CatalogSource::Memory ? "memory" : "link";
  send(MsgType::UpdateSetup, wire::encode(u));
  if (u.catalog_source == wire::CatalogSource::Link) {
    std::ifstream in(catalog_file, std::ios::binary);
    if (!in) fail("cannot read the catalog " + catalog_file);
    std::vector<std::uint8_t> chunk(wire::kMaxPayload);
    std::uint64_t left = u.catalog_bytes;
    while (left > 0) {
      const std::size_t n = left < chunk.size() ? static_cast<std::size_t>(left) : chunk.size();
      chunk.resize(n);
      if (!in.read(reinterpret_cast<char*>(chunk.data()), static_cast<std::streamsize>(n)))
        fail("the catalog " + catalog_file + " ends before its " + std::to_string(u.catalog_bytes) + " bytes");
      send(MsgType::CatalogChunk, chunk);
      left -= n;
    }
  }
  const double normal = reply_timeout_s_;
  reply_timeout_s_ = std::max(normal, load_timeout_s);
  wire::Frame f = receive("the guest's UpdateAck (decoding the catalog " + catalog_file + ")");
  wire::UpdateAck ack;
  if (f.type != static_cast<std::uint8_t>(MsgType::UpdateAck) || !wire::decode(f.payload, ack))
    fail("expected the guest's UpdateAck, got frame type " + std::to_string(f.type));
  if (ack.status != wire::UpdateStatus::Ok)
    fail(std::string("guest refused the online update: ") + wire::update_status_text(ack.status) +
         (ack.text.empty() ? "" : ": " + ack.text) + " (catalog " + catalog_file + ")");
  stats_.guest_heap_catalog = ack.heap_bytes;
  stats_.catalog_references = ack.references;
  stats_.catalog_load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f = receive("the guest's nominal reference");
  reply_timeout_s_ = normal;
  wire::UpdateReply nominal;
  if (f.type != static_cast<std::uint8_t>(MsgType::UpdateReply) || !wire::decode(f.payload, nominal))
    fail("expected the guest's nominal reference, got frame type " + std::to_string(f.type));
  stats_.guest = nominal.counts;
  return nominal.reference;
}

std::optional<msg::ReferenceTrajectory> GuestSession::setup_predictor(const wire::PredictorSetup& p) {
  send(MsgType::PredictorSetup, wire::encode(p));
  wire::Frame f = receive("the guest's UpdateAck of the predictor-corrector's set-up");
  wire::UpdateAck ack;
  if (f.type != static_cast<std::uint8_t>(MsgType::UpdateAck) || !wire::decode(f.payload, ack))
    fail("expected the guest's UpdateAck, got frame type " + std::to_string(f.type));
  if (ack.status != wire::UpdateStatus::Ok)
    fail(std::string("guest refused the predictor-corrector: ") + wire::update_status_text(ack.status) +
         (ack.text.empty() ? "" : ": " + ack.text));
  if (p.role != wire::PredictorRole::Planner) return std::nullopt;
  f = receive("the guest's first plan");
  wire::UpdateReply first;
  if (f.type != static_cast<std::uint8_t>(MsgType::UpdateReply) || !wire::decode(f.payload, first))
    fail("expected the guest's first plan, got frame type " + std::to_string(f.type));
  stats_.guest = first.counts;
  return first.reference;
}

wire::UpdateReply GuestSession::update(const wire::UpdateRequest& q) {
  update_sent_ = std::chrono::steady_clock::now();
  send(MsgType::UpdateRequest, wire::encode(q));
  return next_update_reply(q.tick);
}

wire::UpdateReply GuestSession::next_update_reply(std::uint32_t tick) {
  wire::UpdateReply reply;
  for (;;) {
    const wire::Frame f = receive("the UpdateReply of tick " + std::to_string(tick));
    if (f.type == static_cast<std::uint8_t>(MsgType::UpdateReply) && wire::decode(f.payload, reply) &&
        reply.reference.computed_tick == tick)
      break;
    ++stats_.host_malformed;  // not acted on
  }
  last_update_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - update_sent_).count();
  stats_.update_total_s += last_update_s_;
  stats_.update_max_s = std::max(stats_.update_max_s, last_update_s_);
  last_update_missed_ = stats_.update_slot_s > 0.0 && last_update_s_ > stats_.update_slot_s;
  stats_.update_slot_misses += last_update_missed_ ? 1 : 0;
  ++stats_.updates;
  stats_.guest = reply.counts;
  return reply;
}

void GuestSession::drop_reference(std::uint32_t seq) { send(MsgType::DropReference, wire::encode(wire::DropReference{seq})); }

}  // namespace gnc::bridge
