// Test samples of every topic with every field set (distinct values per origin), field-wise
// equality written independently of the code under test, and a child-process helper.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::dds::test {

// Two or more messages of every topic; `origin` makes the values of two processes differ.
// Vector lengths vary (0, 1, n_points), strings include an empty one and non-ASCII text.
std::vector<msg::Message> make_samples(std::uint32_t origin, std::size_t n_points = 100);

bool equal(const msg::Message& a, const msg::Message& b);

// A DDS domain of its own for a test (a new one per call): in 10..99, apart from the
// launcher's leases (100..199), locked until the process exits so parallel tests never share.
int private_domain();

// Runs the peer helper (gnc_dds_test_peer) with args; returns its pid.
int spawn_peer(const std::vector<std::string>& args);
// Waits for the child up to timeout_s (kills it after); returns its exit code, -1 on timeout
// or abnormal end.
int wait_child(int pid, double timeout_s);

}  // namespace gnc::dds::test
