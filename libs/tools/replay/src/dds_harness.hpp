// Internal: the node executable as a child process over DDS on a leased domain, the other
// nodes of the launch played by stand-in participants (stand_ins.hpp), secured as the
// scenario's transport.security says (a launch's identities, launch_security.hpp).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gnc/replay/child_process.hpp"
#include "gnc/dds/domain_lease.hpp"
#include "gnc/launch/launch_security.hpp"
#include "gnc/scenario/scenario.hpp"
#include "node_harness.hpp"
#include "stand_ins.hpp"

namespace gnc::replay::detail {

class DdsHarness final : public NodeHarness {
 public:
  DdsHarness(msg::NodeId id, const scenario::Scenario& s, const std::string& scenario_path, const std::string& bin_dir,
             const std::string& work_dir);
  ~DdsHarness() override;
  void start() override;
  void feed(const msg::Message& m) override;
  bool settle(std::size_t expected, double timeout_s) override;
  std::string finish(double timeout_s) override;
  const std::vector<msg::Message>& outputs() const override { return outputs_; }
  std::string failure() const override { return failure_; }

 private:
  std::string node_log_tail() const;

  msg::NodeId id_;
  double timeout_s_;
  std::string executable_, scenario_path_, work_dir_;
  dds::DomainLease lease_;
  launch::LaunchSecurity security_;  // as a launch: the node and the stand-ins each with their identity
  std::optional<StandIns> stand_ins_;
  std::optional<ChildProcess> child_;
  std::vector<msg::Message> outputs_;
  std::string failure_;
};

}  // namespace gnc::replay::detail
