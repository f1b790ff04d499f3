// Internal: the node class on an InProcessBus (the default of --drive).
#pragma once

#include <memory>

#include "gnc/bus/in_process_bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"
#include "node_harness.hpp"

namespace gnc::replay::detail {

class InProcessHarness final : public NodeHarness {
 public:
  InProcessHarness(msg::NodeId id, const scenario::Scenario& s);
  void start() override;
  void feed(const msg::Message& m) override;
  bool settle(std::size_t expected, double timeout_s) override;
  std::string finish(double timeout_s) override;
  const std::vector<msg::Message>& outputs() const override { return outputs_; }
  std::string failure() const override { return node_->failure(); }

 private:
  bus::InProcessBus bus_;
  std::unique_ptr<nodes::Node> node_;
  std::vector<msg::Message> outputs_;
};

}  // namespace gnc::replay::detail
