#include "exchange.hpp"

#include <chrono>
#include <vector>

#include "samples.hpp"

namespace gnc::dds::test {
namespace {

const std::vector<msg::Topic> kAll = {msg::Topic::Tick,
                                      msg::Topic::TruthState,
                                      msg::Topic::ImuSample,
                                      msg::Topic::NavEstimate,
                                      msg::Topic::ReferenceTrajectory,
                                      msg::Topic::BankCommand,
                                      msg::Topic::NodeStatus,
                                      msg::Topic::RunResult};

bool is_done(const msg::Message& m, std::uint32_t origin) {
  const auto* s = std::get_if<msg::NodeStatus>(&m);
  return s != nullptr && s->state == msg::NodeState::Done && s->tick == origin;
}

// Checks `got` holds each of `want` exactly once, in order within each topic.
std::string check_origin(const std::vector<msg::Message>& got,
                         const std::vector<msg::Message>& want, const char* who) {
  std::vector<int> seen(want.size(), 0);
  std::vector<int> last(msg::kTopicCount, -1);
  for (const msg::Message& m : got) {
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (!equal(m, want[i])) continue;
      ++seen[i];
      if (static_cast<int>(i) < last[m.index()]) {
        return std::string(who) + ": " + msg::topic_name(msg::topic_of(m)) + " out of order";
      }
      last[m.index()] = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (seen[i] != 1) {
      return std::string(who) + ": sample " + std::to_string(i) + " of " +
             msg::topic_name(msg::topic_of(want[i])) + " received " + std::to_string(seen[i]) +
             " times";
    }
  }
  return "";
}

}  // namespace

std::string exchange_all_topics(DdsBus& bus, std::uint32_t mine, std::uint32_t other,
                                double timeout_s, std::size_t n_points) {
  std::vector<msg::Message> got;
  int other_done = 0, own_done = 0;
  for (msg::Topic t : kAll) {
    bus.subscribe(t, [&](const msg::Message& m) {
      if (is_done(m, other))
        ++other_done;
      else if (is_done(m, mine))
        ++own_done;
      else
        got.push_back(m);
    });
    bus.advertise(t);
  }
  if (!bus.wait_matched(kAll, 1, timeout_s)) return "discovery timed out";
  const std::vector<msg::Message> own = make_samples(mine, n_points),
                                  theirs = make_samples(other, n_points);
  for (const msg::Message& m : own) bus.publish(m);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (got.size() < own.size() + theirs.size()) {
    if (std::chrono::steady_clock::now() > deadline || !bus.poll(timeout_s)) {
      return "received " + std::to_string(got.size()) + " of " +
             std::to_string(own.size() + theirs.size()) + " samples";
    }
  }
  std::string err = check_origin(got, own, "own");
  if (err.empty()) err = check_origin(got, theirs, "other");
  if (!err.empty()) return err;
  bus.publish(msg::NodeStatus{msg::NodeId::Bridge, msg::NodeState::Done, mine, 0, "done"});
  while (!other_done) {
    if (!bus.poll(timeout_s)) return "no handshake from the other side";
  }
  // Anything beyond the handshake would be a duplicate.
  while (bus.poll(0.2)) {
  }
  if (got.size() != own.size() + theirs.size() || own_done != 1 || other_done != 1) {
    return "duplicates: " + std::to_string(got.size()) + " samples, handshakes " +
           std::to_string(own_done) + " own and " + std::to_string(other_done) + " other";
  }
  return "";
}

std::string mesh(DdsBus& bus, int n, std::uint32_t id, double timeout_s) {
  int others = 0;
  bus.subscribe(msg::Topic::Tick,
                [&](const msg::Message& m) { others += std::get<msg::Tick>(m).tick_number != id; });
  bus.advertise(msg::Topic::Tick);
  if (!bus.wait_matched({msg::Topic::Tick}, n - 1, timeout_s)) {
    return "mesh: matched " + std::to_string(bus.matched_readers(msg::Topic::Tick)) +
           " readers and " + std::to_string(bus.matched_writers(msg::Topic::Tick)) +
           " writers of " + std::to_string(n - 1);
  }
  bus.publish(msg::Tick{id, 0.0, 0, false});
  while (others < n - 1) {
    if (!bus.poll(timeout_s)) return "mesh: " + std::to_string(others) + " ticks of others";
  }
  return "";
}

std::string echo(DdsBus& bus, double timeout_s) {
  bool stop = false;
  bus.advertise(msg::Topic::TruthState);
  bus.advertise(msg::Topic::ReferenceTrajectory);
  bus.subscribe(msg::Topic::TruthState, [&](const msg::Message& m) {
    msg::TruthState s = std::get<msg::TruthState>(m);
    if (s.tick % 2 != 0) return;  // our own echo
    ++s.tick;
    bus.publish(s);
  });
  bus.subscribe(msg::Topic::ReferenceTrajectory, [&](const msg::Message& m) {
    msg::ReferenceTrajectory r = std::get<msg::ReferenceTrajectory>(m);
    if (r.seq % 2 != 0) return;
    ++r.seq;
    bus.publish(r);
  });
  bus.subscribe(msg::Topic::RunResult, [&](const msg::Message&) { stop = true; });
  while (!stop) {
    if (!bus.poll(timeout_s)) return "echo: nothing arrived within the timeout";
  }
  return "";
}

}  // namespace gnc::dds::test
