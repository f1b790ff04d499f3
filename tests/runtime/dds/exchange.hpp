// The two-process protocols the tests and the benchmark run (one side in the test process,
// the other in gnc_dds_test_peer).
#pragma once

#include <cstdint>
#include <string>

#include "gnc/dds/dds_bus.hpp"

namespace gnc::dds::test {

// Both sides publish make_samples(own origin) on every topic and check that they receive the
// other side's samples and their own (locally) exactly once each, in publication order per
// topic and origin, with every field equal. Ends with a handshake so that neither side leaves
// before the other has everything. Returns "" on success, else what went wrong.
// n_points: length of the first ReferenceTrajectory's arrays (make_samples).
std::string exchange_all_topics(DdsBus& bus, std::uint32_t mine, std::uint32_t other,
                                double timeout_s, std::size_t n_points = 100);

inline constexpr int kDefaultCount = 2000;

// One of n participants that must all discover each other: waits until its Tick writer and
// reader are matched with the n - 1 others, publishes one Tick (tick = id), and returns once
// it has received the n - 1 ticks of the others.
std::string mesh(DdsBus& bus, int n, std::uint32_t id, double timeout_s);

// Echo side of the latency benchmark: republishes TruthState with an even tick as tick + 1
// and ReferenceTrajectory with an even seq as seq + 1, until a RunResult arrives.
std::string echo(DdsBus& bus, double timeout_s);

}  // namespace gnc::dds::test
