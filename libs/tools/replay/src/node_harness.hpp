// Internal: a driven node behind one interface, in process or as a DDS child process.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::replay::detail {

class NodeHarness {
 public:
  virtual ~NodeHarness() = default;
  // Starts the node (its start-up outputs may follow).
  virtual void start() = 0;
  // Publishes a recorded input to the node.
  virtual void feed(const msg::Message& m) = 0;
  // Delivers until the node has produced `expected` outputs in total; false (with failure())
  // when it cannot (in process: never waits; dds: no progress for timeout_s, or the node died).
  virtual bool settle(std::size_t expected, double timeout_s) = 0;
  // Ends the node; returns what went wrong (empty: clean end).
  virtual std::string finish(double timeout_s) = 0;
  virtual const std::vector<msg::Message>& outputs() const = 0;
  virtual std::string failure() const = 0;
};

}  // namespace gnc::replay::detail
