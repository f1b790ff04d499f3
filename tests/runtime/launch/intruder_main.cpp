// A process that joins a launch's domain and attacks its lockstep (launch_test.cpp):
//   gnc_launch_test_intruder DOMAIN MODE SECONDS
// It follows the environment's Tick and answers every tick with a forged sample:
//   bank     BankCommand for that tick, bank 180 deg (what the drag tracker would never command)
//   status   NodeStatus Failed in navigation's name
//   tick     Tick final, with refs_published + 1000 (ends or stalls the drag tracker)
//   copycat  as bank, from a participant that copies the name and the user_data (the launch
//            identity) of the launch's drag_tracking participant
// It stops SECONDS after it started, or 2 s after the run's RunResult. Exit 0 when it joined
// the run and wrote at least one forged sample, 1 otherwise, 2 on bad arguments.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gnc/dds/convert.hpp"
#include "gnc/dds/dds_config.hpp"
#include "gnc/dds/topic_qos.hpp"
#include "gnc/idl/BankCommandPubSubTypes.h"
#include "gnc/idl/NodeStatusPubSubTypes.h"
#include "gnc/idl/RunResultPubSubTypes.h"
#include "gnc/idl/TickPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using Clock = std::chrono::steady_clock;

namespace {

// The name and user_data of the participant called `wanted`, once discovered.
struct Scout final : public fdds::DomainParticipantListener {
  explicit Scout(std::string w) : wanted(std::move(w)) {}
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.info.m_participantName.to_string() != wanted) return;
    std::lock_guard<std::mutex> lk(mutex);
    user_data = info.info.m_userData.data_vec();
    found.notify_all();
  }
  std::string wanted;
  std::mutex mutex;
  std::condition_variable found;
  std::optional<std::vector<rtps::octet>> user_data;
};

// The ticks the environment publishes, and whether the run ended.
struct Follower final : public fdds::DataReaderListener {
  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    if (r->type().get_type_name() == "gnc::idl::Tick") {
      gnc::idl::Tick t;
      while (r->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data && info.sample_identity.writer_guid().guidPrefix != own) add(gnc::dds::from_idl(t), false);
    } else {
      gnc::idl::RunResult res;
      while (r->take_next_sample(&res, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) add({}, true);
    }
  }
  void add(const gnc::msg::Tick& t, bool end) {
    std::lock_guard<std::mutex> lk(mutex);
    if (end) ended = Clock::now();
    if (!end && !t.final) ticks.push_back(t);
    arrived.notify_all();
  }
  rtps::GuidPrefix_t own;
  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<gnc::msg::Tick> ticks;
  std::optional<Clock::time_point> ended;
};

fdds::Topic* topic(fdds::DomainParticipant* p, fdds::TopicDataType* type, gnc::msg::Topic t) {
  fdds::TypeSupport ts(type);
  ts.register_type(p);
  return p->create_topic(gnc::msg::topic_name(t), ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s DOMAIN bank|status|tick|copycat SECONDS\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[2];
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::atof(argv[3])));
  gnc::dds::DdsConfig cfg;  // loopback only, as every participant of the project
  cfg.domain_id = std::atoi(argv[1]);
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = gnc::dds::participant_qos(cfg, "intruder");
  if (mode == "copycat") {
    Scout scout("gnc-drag_tracking");
    fdds::DomainParticipant* look = factory->create_participant(cfg.domain_id, qos, &scout);
    std::unique_lock<std::mutex> lk(scout.mutex);
    scout.found.wait_until(lk, end, [&] { return scout.user_data.has_value(); });
    if (!scout.user_data) {
      std::fprintf(stderr, "intruder: no drag_tracking participant on domain %d\n", cfg.domain_id);
      return 1;
    }
    qos.name("gnc-drag_tracking");
    qos.user_data().data_vec(*scout.user_data);
    lk.unlock();
    factory->delete_participant(look);
  } else if (mode != "bank" && mode != "status" && mode != "tick") {
    std::fprintf(stderr, "intruder: unknown mode %s\n", mode.c_str());
    return 2;
  }
  fdds::DomainParticipant* p = factory->create_participant(cfg.domain_id, qos);
  Follower follower;
  follower.own = p->guid().guidPrefix;
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  using gnc::msg::Topic;
  fdds::Topic* tick_topic = topic(p, new gnc::idl::TickPubSubType(), Topic::Tick);
  sub->create_datareader(tick_topic, gnc::dds::reader_qos(Topic::Tick), &follower);
  sub->create_datareader(topic(p, new gnc::idl::RunResultPubSubType(), Topic::RunResult),
                         gnc::dds::reader_qos(Topic::RunResult), &follower);
  const Topic forged = mode == "status" ? Topic::NodeStatus : mode == "tick" ? Topic::Tick : Topic::BankCommand;
  fdds::Topic* forged_topic =
      forged == Topic::Tick ? tick_topic
                            : topic(p, forged == Topic::NodeStatus ? static_cast<fdds::TopicDataType*>(new gnc::idl::NodeStatusPubSubType())
                                                                  : new gnc::idl::BankCommandPubSubType(),
                                    forged);
  fdds::DataWriter* w = pub->create_datawriter(forged_topic, gnc::dds::writer_qos(forged, 1.0));
  long written = 0;
  for (;;) {
    std::unique_lock<std::mutex> lk(follower.mutex);
    follower.arrived.wait_until(lk, std::min<Clock::time_point>(end, Clock::now() + std::chrono::milliseconds(100)),
                                [&] { return !follower.ticks.empty(); });
    if (Clock::now() >= end || (follower.ended && Clock::now() - *follower.ended > std::chrono::seconds(2))) break;
    if (follower.ticks.empty()) continue;
    const gnc::msg::Tick t = follower.ticks.front();
    follower.ticks.pop_front();
    lk.unlock();
    if (forged == Topic::BankCommand) {
      gnc::idl::BankCommand c = gnc::dds::to_idl(gnc::msg::BankCommand{t.tick_number, t.time_s, 3.14159, -1.0, 0.0, 0.0, 1, 0});
      written += w->write(&c) ? 1 : 0;
    } else if (forged == Topic::NodeStatus) {
      gnc::idl::NodeStatus s = gnc::dds::to_idl(gnc::msg::NodeStatus{gnc::msg::NodeId::Navigation,
                                                                     gnc::msg::NodeState::Failed, t.tick_number, 0, "forged"});
      written += w->write(&s) ? 1 : 0;
    } else {
      gnc::idl::Tick f = gnc::dds::to_idl(gnc::msg::Tick{t.tick_number + 1, t.time_s, t.refs_published + 1000, true});
      written += w->write(&f) ? 1 : 0;
    }
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  std::fprintf(stderr, "intruder: %ld forged %s samples written\n", written, gnc::msg::topic_name(forged));
  return written > 0 ? 0 : 1;
}
