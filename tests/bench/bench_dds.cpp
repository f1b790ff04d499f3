// gnc_bench_dds: round-trip latency between two processes over DdsBus (loopback/SHM), for a
// TruthState (~200 bytes of CDR) and a ReferenceTrajectory of 100 points (~9 kB). The echo
// side is gnc_dds_test_peer. Reports the median and p99 of the round trips.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "exchange.hpp"
#include "gnc/dds/topic_types.hpp"
#include "samples.hpp"

namespace {

using namespace gnc;

struct Session {
  Session() : domain(dds::test::private_domain()) {
    peer = dds::test::spawn_peer({"echo", std::to_string(domain)});
    dds::DdsConfig cfg;
    cfg.domain_id = domain;
    cfg.timeout_s = 10.0;
    bus = std::make_unique<dds::DdsBus>(cfg, "bench");
    for (msg::Topic t : {msg::Topic::TruthState, msg::Topic::ReferenceTrajectory}) {
      bus->subscribe(t, [this](const msg::Message& m) { last = m; });
      bus->advertise(t);
    }
    bus->advertise(msg::Topic::RunResult);
    if (!bus->wait_matched({msg::Topic::TruthState, msg::Topic::ReferenceTrajectory}, 1, 20.0)) {
      throw std::runtime_error("bench: the echo peer was not discovered");
    }
  }
  ~Session() {
    bus->publish(msg::RunResult{});
    bus.reset();
    dds::test::wait_child(peer, 20.0);
  }
  int domain;
  int peer;
  std::unique_ptr<dds::DdsBus> bus;
  msg::Message last;
};

Session& session() {
  static Session s;
  return s;
}

template <typename Set, typename Odd>
void round_trip(benchmark::State& state, msg::Message sample, Set set, Odd is_echo) {
  Session& s = session();
  std::vector<double> us;
  std::uint32_t k = 0;
  for (auto _ : state) {
    k += 2;
    set(sample, k);
    const auto t0 = std::chrono::steady_clock::now();
    s.bus->publish(sample);
    for (;;) {  // own copy first (local), then the echo
      if (!s.bus->poll(5.0)) {
        state.SkipWithError("echo timed out");
        return;
      }
      if (is_echo(s.last, k)) break;
    }
    us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  if (us.empty()) return;
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["cdr_bytes"] = static_cast<double>(dds::serialize(sample).size());
}

void BM_RoundTripTruthState(benchmark::State& state) {
  msg::TruthState t;
  t.altitude_m = 125000.0;
  round_trip(
      state, t, [](msg::Message& m, std::uint32_t k) { std::get<msg::TruthState>(m).tick = k; },
      [](const msg::Message& m, std::uint32_t k) {
        const auto* e = std::get_if<msg::TruthState>(&m);
        return e != nullptr && e->tick == k + 1;
      });
}

void BM_RoundTripReference100(benchmark::State& state) {
  msg::Message r = dds::test::make_samples(1, 100)[4];
  round_trip(
      state, r,
      [](msg::Message& m, std::uint32_t k) { std::get<msg::ReferenceTrajectory>(m).seq = k; },
      [](const msg::Message& m, std::uint32_t k) {
        const auto* e = std::get_if<msg::ReferenceTrajectory>(&m);
        return e != nullptr && e->seq == k + 1;
      });
}

BENCHMARK(BM_RoundTripTruthState)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RoundTripReference100)->Iterations(2000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
