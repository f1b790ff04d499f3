// The lockstep protocol makes results independent of message arrival order: the same node
// classes over a bus that delivers its pending messages in a seeded random order (as DDS may,
// across writers) produce exactly the in-process run's log.
#include <gtest/gtest.h>

#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "gnc/bus/bus.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;

namespace {

class ShufflingBus final : public bus::Bus {
 public:
  explicit ShufflingBus(uint64_t seed) : rng_(seed) {}
  void publish(const msg::Message& m) override { queue_.push_back(m); }
  void subscribe(msg::Topic t, bus::Handler h) override { handlers_[static_cast<int>(t)].push_back(std::move(h)); }
  void run() {
    while (!queue_.empty()) {
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, queue_.size() - 1)(rng_);
      const msg::Message m = queue_[i];
      queue_.erase(queue_.begin() + static_cast<long>(i));
      for (const auto& h : handlers_[m.index()]) h(m);
    }
  }

 private:
  std::mt19937_64 rng_;
  std::deque<msg::Message> queue_;
  std::vector<bus::Handler> handlers_[msg::kTopicCount];
};

}  // namespace

TEST(ArrivalOrder, ShuffledDeliveryGivesTheSameRun) {
  scenario::Scenario s = scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  s.navigation.altitude_noise_m = 5.0;  // exercise the seeded noise too
  s.imu.drag_noise_mps2 = 0.02;
  const launch::InProcessRun reference = launch::run_in_process(s);
  for (uint64_t seed : {1u, 2u}) {
    ShufflingBus bus(seed);
    std::vector<std::unique_ptr<nodes::Node>> all;
    for (msg::NodeId id : nodes::launch_nodes(s)) all.push_back(nodes::make_node(id, s, bus));
    for (const auto& n : all) n->start();
    bus.run();
    const auto& env = static_cast<const nodes::EnvironmentNode&>(*all.front());
    ASSERT_TRUE(env.finished()) << env.waiting_for();
    EXPECT_EQ(env.log().csv(), reference.trajectory_csv) << "seed " << seed;
  }
}
