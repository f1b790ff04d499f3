#include "dds_harness.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/supervisor.hpp"
#include "gnc/nodes/node_factory.hpp"

namespace gnc::replay::detail {

namespace {
using Clock = std::chrono::steady_clock;
}

DdsHarness::DdsHarness(msg::NodeId id, const scenario::Scenario& s, const std::string& scenario_path,
                       const std::string& bin_dir, const std::string& work_dir)
    : id_(id),
      timeout_s_(s.transport.timeout_s),
      executable_(bin_dir + "/" + launch::node_executable(id)),
      scenario_path_(scenario_path),
      work_dir_(work_dir),
      lease_(dds::DomainLease::acquire()),
      security_(s, lease_.domain_id(), false, std::cerr) {
  dds::DdsConfig cfg;  // loopback only (dds_config.hpp defaults)
  cfg.domain_id = lease_.domain_id();
  cfg.timeout_s = s.transport.timeout_s;
  stand_ins_.emplace(
      cfg, nodes::launch_nodes(s), std::set<msg::NodeId>{id}, [this](const msg::Message& m) { outputs_.push_back(m); },
      [this, &s](msg::NodeId x) { return security_.identity(launch::process_identity(x, s)); });
}

DdsHarness::~DdsHarness() {
  child_.reset();  // ends a child still running
  stand_ins_.reset();
  dds::remove_domain_ports(lease_.domain_id());
}

void DdsHarness::start() {
  std::vector<std::string> argv{executable_, "--scenario", scenario_path_, "--domain",
                                std::to_string(lease_.domain_id()), "--out", work_dir_};
  for (const std::string& a : security_.node_args()) argv.push_back(a);
  child_.emplace(argv, work_dir_ + "/node.log");
  const std::string unmatched = stand_ins_->wait_matched(timeout_s_);
  if (!unmatched.empty())
    throw std::runtime_error(launch::node_executable(id_) + " did not match the " + unmatched + " stand-in within " +
                             std::to_string(timeout_s_) + " s" + node_log_tail());
}

void DdsHarness::feed(const msg::Message& m) {
  if (!stand_ins_->publish(m))
    throw std::logic_error(std::string("no stand-in publishes ") + msg::topic_name(msg::topic_of(m)));
}

bool DdsHarness::settle(std::size_t expected, double timeout_s) {
  auto last = Clock::now();
  while (outputs_.size() < expected) {
    if (stand_ins_->poll(0.002)) {
      last = Clock::now();
      continue;
    }
    if (!child_->running()) {
      failure_ = launch::node_executable(id_) + " ended (" + child_->status_text() + ") after " +
                 std::to_string(outputs_.size()) + " of " + std::to_string(expected) + " outputs" + node_log_tail();
      return false;
    }
    if (Clock::now() - last > std::chrono::duration<double>(timeout_s)) {
      failure_ = launch::node_executable(id_) + " produced " + std::to_string(outputs_.size()) + " of " +
                 std::to_string(expected) + " outputs, then nothing for " + std::to_string(timeout_s) + " s" +
                 node_log_tail();
      return false;
    }
  }
  return true;
}

std::string DdsHarness::finish(double timeout_s) {
  if (!child_) return failure_;
  if (failure_.empty() && !child_->wait(timeout_s))
    failure_ = launch::node_executable(id_) + " did not end within " + std::to_string(timeout_s) + " s after the run";
  child_->terminate(2.0);
  stand_ins_->poll(0.0);
  if (failure_.empty() && !child_->exited_cleanly())
    failure_ = launch::node_executable(id_) + " ended with " + child_->status_text() + node_log_tail();
  return failure_;
}

std::string DdsHarness::node_log_tail() const {
  std::ifstream f(work_dir_ + "/node.log");
  std::stringstream s;
  s << f.rdbuf();
  std::string text = s.str();
  if (text.empty()) return "";
  if (text.size() > 600) text = "..." + text.substr(text.size() - 600);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return "; its log: " + text;
}

}  // namespace gnc::replay::detail
