#include "dds_harness.hpp"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/supervisor.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/replay/drive.hpp"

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
      lease_(dds::DomainLease::acquire()) {
  dds::DdsConfig cfg;  // loopback only (dds_config.hpp defaults)
  cfg.domain_id = lease_.domain_id();
  cfg.timeout_s = s.transport.timeout_s;
  std::vector<bool> collected(msg::kTopicCount, false);
  for (msg::NodeId other : nodes::launch_nodes(s)) {
    if (other == id) continue;
    auto bus = std::make_unique<dds::DdsBus>(cfg, std::string("gnc-replay-") + msg::node_name(other));
    for (int i = 0; i < msg::kTopicCount; ++i) {
      const auto t = static_cast<msg::Topic>(i);
      if (nodes::publishers(t).count(other) && nodes::subscribers(t).count(id)) bus->advertise(t);
      if (!nodes::subscribers(t).count(other) || !nodes::publishers(t).count(id)) continue;
      // One stand-in collects each output topic; the others only hold a reader for matching.
      if (collected[i]) {
        bus->subscribe(t, [](const msg::Message&) {});
      } else {
        collected[i] = true;
        bus->subscribe(t, [this](const msg::Message& m) {
          if (is_output(id_, m)) outputs_.push_back(m);
        });
      }
    }
    stand_ins_[other] = std::move(bus);
  }
}

DdsHarness::~DdsHarness() {
  child_.reset();  // ends a child still running
  stand_ins_.clear();
  dds::remove_domain_ports(lease_.domain_id());
}

void DdsHarness::start() {
  child_.emplace(std::vector<std::string>{executable_, "--scenario", scenario_path_, "--domain",
                                          std::to_string(lease_.domain_id()), "--out", work_dir_},
                 work_dir_ + "/node.log");
  for (auto& [other, bus] : stand_ins_) {
    std::vector<msg::Topic> facing;
    for (int i = 0; i < msg::kTopicCount; ++i) {
      const auto t = static_cast<msg::Topic>(i);
      if ((nodes::publishers(t).count(other) && nodes::subscribers(t).count(id_)) ||
          (nodes::subscribers(t).count(other) && nodes::publishers(t).count(id_)))
        facing.push_back(t);
    }
    if (!bus->wait_matched(facing, 1, timeout_s_))
      throw std::runtime_error(launch::node_executable(id_) + " did not match the " + msg::node_name(other) +
                               " stand-in within " + std::to_string(timeout_s_) + " s" + node_log_tail());
  }
}

void DdsHarness::feed(const msg::Message& m) {
  const auto& pubs = nodes::publishers(msg::topic_of(m));
  for (auto& [other, bus] : stand_ins_)
    if (pubs.count(other)) {
      bus->publish(m);
      return;
    }
  throw std::logic_error(std::string("no stand-in publishes ") + msg::topic_name(msg::topic_of(m)));
}

bool DdsHarness::poll_all() {
  bool any = false;
  for (auto& [other, bus] : stand_ins_)
    while (bus->poll(0.0)) any = true;
  return any;
}

bool DdsHarness::settle(std::size_t expected, double timeout_s) {
  auto last = Clock::now();
  while (outputs_.size() < expected) {
    if (poll_all()) {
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
    stand_ins_.begin()->second->poll(0.002);
  }
  return true;
}

std::string DdsHarness::finish(double timeout_s) {
  if (!child_) return failure_;
  if (failure_.empty() && !child_->wait(timeout_s))
    failure_ = launch::node_executable(id_) + " did not end within " + std::to_string(timeout_s) + " s after the run";
  child_->terminate(2.0);
  poll_all();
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
