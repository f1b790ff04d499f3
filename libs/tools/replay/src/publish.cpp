#include "gnc/replay/publish.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/replay/message_fields.hpp"
#include "gnc/security/keystore.hpp"
#include "stand_ins.hpp"

namespace gnc::replay {

namespace {

using Clock = std::chrono::steady_clock;

bool selected(const PublishOptions& o, msg::Topic t) {
  return o.topics.empty() || std::find(o.topics.begin(), o.topics.end(), t) != o.topics.end();
}

bool stopping(const PublishOptions& o) { return o.stop && o.stop->load(); }

const std::set<msg::NodeId> kLaunch = {msg::NodeId::Environment, msg::NodeId::Navigation,
                                       msg::NodeId::TrajectoryUpdate, msg::NodeId::DragTracking};

// A node is live when none of the topics only it publishes is selected.
std::set<msg::NodeId> live_nodes(const PublishOptions& o) {
  std::set<msg::NodeId> live;
  for (msg::NodeId n : kLaunch) {
    bool own_selected = false;
    for (int i = 0; i < msg::kTopicCount; ++i) {
      const auto t = static_cast<msg::Topic>(i);
      if (nodes::publishers(t) == std::set<msg::NodeId>{n} && selected(o, t)) own_selected = true;
    }
    if (!own_selected) live.insert(n);
  }
  return live;
}

void wait_readers(dds::DdsBus& bus, const std::vector<msg::Topic>& topics, int n, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  for (msg::Topic t : topics)
    while (bus.matched_readers(t) < n) {
      if (Clock::now() > end)
        throw std::runtime_error(std::string("--wait-subscribers: ") + msg::topic_name(t) + " has " +
                                 std::to_string(bus.matched_readers(t)) + " of " + std::to_string(n) +
                                 " readers after " + std::to_string(timeout_s) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

PublishReport publish_timed(const Recording& rec, const PublishOptions& o) {
  PublishReport r;
  const auto t_start = Clock::now();
  std::vector<const RecordedMessage*> msgs;
  std::set<msg::Topic> topics;
  for (const RecordedMessage& m : rec.messages)
    if (selected(o, m.topic)) {
      msgs.push_back(&m);
      topics.insert(m.topic);
    }
  dds::DdsBus bus(o.dds, "gnc-replay");
  for (msg::Topic t : topics) bus.advertise(t);
  if (o.wait_subscribers > 0) wait_readers(bus, {topics.begin(), topics.end()}, o.wait_subscribers, o.dds.timeout_s);
  if (msgs.empty()) return r;
  const std::uint64_t origin = msgs.front()->log_time_ns + static_cast<std::uint64_t>(o.start_offset_s * 1e9);
  do {
    const auto pass_start = Clock::now();
    for (const RecordedMessage* m : msgs) {
      if (m->log_time_ns < origin) continue;
      if (o.rate > 0.0) {
        const auto due = pass_start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((m->log_time_ns - origin) * 1e-9 / o.rate));
        while (Clock::now() < due && !stopping(o))
          std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(20)));
      }
      if (stopping(o)) break;
      bus.publish(m->value);
      ++r.published;
    }
    if (stopping(o)) break;
    ++r.passes;
  } while (o.loop);
  r.stopped = stopping(o);
  bus.flush(o.dds.timeout_s);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return r;
}

PublishReport publish_lockstep(const Recording& rec, const PublishOptions& o) {
  PublishReport r;
  const auto t_start = Clock::now();
  const std::set<msg::NodeId> live = live_nodes(o);
  if (live.count(msg::NodeId::Environment))
    throw std::invalid_argument(
        "--lockstep: the environment's topics (gnc/tick, gnc/truth_state, gnc/imu_sample, gnc/run_result) must be "
        "replayed: the replay owns the clock");
  r.live.assign(live.begin(), live.end());
  struct Group {
    std::vector<const msg::Message*> inputs;
    std::uint64_t outputs = 0;
  };
  std::map<std::int64_t, Group> groups;
  for (const RecordedMessage& m : rec.messages) {
    if (live.count(detail::publisher_of(m.value))) {
      // Awaited when a stand-in reads it (samples between two live nodes stay between them).
      bool read = false;
      for (msg::NodeId n : nodes::subscribers(m.topic)) read = read || !live.count(n);
      if (read) ++groups[tick_group(m.value)].outputs;
    } else if (selected(o, m.topic)) groups[tick_group(m.value)].inputs.push_back(&m.value);
  }
  std::vector<msg::Message> received;
  std::unique_ptr<dds::DdsBus> plain;  // no live node: one participant publishes everything
  std::unique_ptr<detail::StandIns> stand_ins;
  if (live.empty()) {
    plain = std::make_unique<dds::DdsBus>(o.dds, "gnc-replay");
    std::set<msg::Topic> topics;
    for (const RecordedMessage& m : rec.messages)
      if (selected(o, m.topic)) topics.insert(m.topic);
    for (msg::Topic t : topics) plain->advertise(t);
    if (o.wait_subscribers > 0) wait_readers(*plain, {topics.begin(), topics.end()}, o.wait_subscribers, o.dds.timeout_s);
  } else {
    detail::IdentityOf identity_of;
    if (!o.keystore.empty())
      identity_of = [&o](msg::NodeId x) -> std::optional<dds::SecurityFiles> {
        return security::identity_files(o.keystore, msg::node_name(x));
      };
    stand_ins = std::make_unique<detail::StandIns>(
        o.dds, kLaunch, live, [&received](const msg::Message& m) { received.push_back(m); }, identity_of);
    // The live nodes report Ready only once their endpoints are matched with the stand-ins.
    const std::string unmatched = stand_ins->wait_matched(o.dds.timeout_s);
    if (!unmatched.empty())
      throw std::runtime_error("--lockstep: the live nodes did not match the " + unmatched + " stand-in within " +
                               std::to_string(o.dds.timeout_s) + " s (are they running on domain " +
                               std::to_string(o.dds.domain_id) + "?)");
  }
  std::uint64_t expected = 0;
  for (const auto& [tick, g] : groups) {
    if (stopping(o)) break;
    for (const msg::Message* m : g.inputs) {
      if (plain) plain->publish(*m);
      else if (!stand_ins->publish(*m)) continue;
      ++r.published;
    }
    expected += g.outputs;
    auto last = Clock::now();
    while (stand_ins && received.size() < expected && !stopping(o)) {
      if (stand_ins->poll(0.005)) {
        last = Clock::now();
      } else if (Clock::now() - last > std::chrono::duration<double>(o.dds.timeout_s)) {
        throw std::runtime_error("--lockstep: the live nodes published " + std::to_string(received.size()) + " of " +
                                 std::to_string(expected) + " recorded samples up to tick " + std::to_string(tick) +
                                 ", then nothing for " + std::to_string(o.dds.timeout_s) + " s");
      }
    }
    if (tick != kStartGroup && tick != kEndGroup) ++r.ticks;
  }
  if (stand_ins) stand_ins->poll(0.0);
  if (plain) plain->flush(o.dds.timeout_s);
  r.live_outputs = received.size();
  r.stopped = stopping(o);
  r.passes = r.stopped ? 0 : 1;
  r.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return r;
}

}  // namespace

PublishReport publish_recording(const Recording& rec, const PublishOptions& o) {
  if (o.rate < 0.0) throw std::invalid_argument("--rate must be >= 0 (0: as fast as possible)");
  if (o.start_offset_s < 0.0) throw std::invalid_argument("--start-offset must be >= 0");
  if (o.lockstep && (o.loop || o.start_offset_s > 0.0))
    throw std::invalid_argument("--lockstep replays a run from its first tick once: no --loop or --start-offset");
  return o.lockstep ? publish_lockstep(rec, o) : publish_timed(rec, o);
}

}  // namespace gnc::replay
