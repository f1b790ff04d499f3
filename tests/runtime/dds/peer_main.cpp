// gnc_dds_test_peer: the other process of the DDS tests and benchmark.
//   gnc_dds_test_peer exchange DOMAIN [POINTS]  (exchange_all_topics, origin 2 against 1)
//   gnc_dds_test_peer count DOMAIN N    (receives N ticks 0..N-1, reports by NodeStatus)
//   gnc_dds_test_peer mesh DOMAIN N ID  (one of N participants that must all meet)
//   gnc_dds_test_peer echo DOMAIN       (latency benchmark echo)
// Exit code 0 on success, 1 on a failed check (reason on stderr), 2 on bad arguments.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "exchange.hpp"

namespace {

constexpr double kTimeout_s = 20.0;

std::string count_ticks(gnc::dds::DdsBus& bus, int n) {
  using namespace gnc;
  int received = 0;
  std::string error;
  bus.subscribe(msg::Topic::Tick, [&](const msg::Message& m) {
    const auto& t = std::get<msg::Tick>(m);
    if (error.empty() && t.tick_number != static_cast<uint32_t>(received)) {
      error = "tick " + std::to_string(t.tick_number) + " arrived as number " + std::to_string(received);
    }
    ++received;
  });
  bus.advertise(msg::Topic::NodeStatus);
  if (!bus.wait_matched({msg::Topic::Tick, msg::Topic::NodeStatus}, 1, kTimeout_s)) {
    return "count: discovery timed out";
  }
  while (received < n) {
    if (!bus.poll(kTimeout_s)) {
      error = "count: " + std::to_string(received) + " of " + std::to_string(n) + " ticks";
      break;
    }
  }
  if (bus.poll(0.2)) error = "count: more ticks than sent";
  bus.publish(msg::NodeStatus{msg::NodeId::Bridge,
                              error.empty() ? msg::NodeState::Done : msg::NodeState::Failed,
                              static_cast<uint32_t>(received), 0, error});
  return error;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s exchange|count|mesh|echo DOMAIN [N [ID]]\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  gnc::dds::DdsConfig cfg;
  cfg.domain_id = std::atoi(argv[2]);
  cfg.timeout_s = kTimeout_s;
  std::string error;
  {
    gnc::dds::DdsBus bus(cfg, "gnc_dds_test_peer");
    if (mode == "exchange") {
      const std::size_t points = argc >= 4 ? std::strtoul(argv[3], nullptr, 10) : 100;
      error = gnc::dds::test::exchange_all_topics(bus, 2, 1, kTimeout_s, points);
    } else if (mode == "count" && argc == 4) {
      error = count_ticks(bus, std::atoi(argv[3]));
    } else if (mode == "mesh" && argc == 5) {
      error = gnc::dds::test::mesh(bus, std::atoi(argv[3]),
                                   static_cast<uint32_t>(std::atoi(argv[4])), kTimeout_s);
    } else if (mode == "echo") {
      error = gnc::dds::test::echo(bus, kTimeout_s);
    } else {
      std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
      return 2;
    }
  }
  if (!error.empty())
    std::fprintf(stderr, "gnc_dds_test_peer %s: %s\n", mode.c_str(), error.c_str());
  return error.empty() ? 0 : 1;
}
