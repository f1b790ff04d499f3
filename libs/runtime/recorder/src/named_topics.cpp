#include "gnc/recorder/named_topics.hpp"

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>

#include "gnc/dds/convert.hpp"
#include "gnc/dds/topic_qos.hpp"
#include "gnc/idl/BankCommandPubSubTypes.h"
#include "gnc/idl/ImuSamplePubSubTypes.h"
#include "gnc/idl/NavEstimatePubSubTypes.h"
#include "gnc/idl/NodeStatusPubSubTypes.h"
#include "gnc/idl/ReferenceTrajectoryPubSubTypes.h"
#include "gnc/idl/RunResultPubSubTypes.h"
#include "gnc/idl/TickPubSubTypes.h"
#include "gnc/idl/TruthStatePubSubTypes.h"
#include "gnc/recorder/topic_selection.hpp"

namespace fdds = eprosima::fastdds::dds;

namespace gnc::recorder {

NamedTopic parse_named_topic(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--extra-topic '" + text + "': expected NAME=TYPE, e.g. gnc/load/00=gnc/imu");
  const std::string name = text.substr(0, eq);
  for (int i = 0; i < msg::kTopicCount; ++i)
    if (name == msg::topic_name(static_cast<msg::Topic>(i)))
      throw std::invalid_argument("--extra-topic '" + text + "': " + name + " is a project topic (use --topics)");
  try {
    return {name, select_topics({text.substr(eq + 1)}, "").front()};
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("--extra-topic '" + text + "': " + e.what());
  }
}

namespace detail {

// Type-specific operations behind one interface (a generated PubSubType and its conversions).
struct TypeOps {
  virtual ~TypeOps() = default;
  virtual fdds::TopicDataType* new_type() const = 0;
  virtual bool write(fdds::DataWriter& w, const msg::Message& m) const = 0;
  virtual bool take(fdds::DataReader& r, msg::Message& out, bool& valid) const = 0;
};

template <class M, class Idl, class PubSub>
struct TypeOpsT final : TypeOps {
  fdds::TopicDataType* new_type() const override { return new PubSub(); }
  bool write(fdds::DataWriter& w, const msg::Message& m) const override {
    Idl d = dds::to_idl(std::get<M>(m));
    return w.write(&d);
  }
  bool take(fdds::DataReader& r, msg::Message& out, bool& valid) const override {
    Idl d;
    fdds::SampleInfo info;
    if (r.take_next_sample(&d, &info) != ReturnCode_t::RETCODE_OK) return false;
    valid = info.valid_data;
    if (valid) out = dds::from_idl(d);
    return true;
  }
};

const TypeOps& type_ops(msg::Topic t) {
  static const TypeOpsT<msg::Tick, idl::Tick, idl::TickPubSubType> tick;
  static const TypeOpsT<msg::TruthState, idl::TruthState, idl::TruthStatePubSubType> truth;
  static const TypeOpsT<msg::ImuSample, idl::ImuSample, idl::ImuSamplePubSubType> imu;
  static const TypeOpsT<msg::NavEstimate, idl::NavEstimate, idl::NavEstimatePubSubType> nav;
  static const TypeOpsT<msg::ReferenceTrajectory, idl::ReferenceTrajectory, idl::ReferenceTrajectoryPubSubType> ref;
  static const TypeOpsT<msg::BankCommand, idl::BankCommand, idl::BankCommandPubSubType> bank;
  static const TypeOpsT<msg::NodeStatus, idl::NodeStatus, idl::NodeStatusPubSubType> status;
  static const TypeOpsT<msg::RunResult, idl::RunResult, idl::RunResultPubSubType> result;
  const TypeOps* all[msg::kTopicCount] = {&tick, &truth, &imu, &nav, &ref, &bank, &status, &result};
  return *all[static_cast<int>(t)];
}

struct NamedEndpoint final : fdds::DataReaderListener, fdds::DataWriterListener {
  NamedEndpoint(NamedTopicEndpoints& o, std::size_t i, const TypeOps& t) : owner(o), index(i), ops(t) {}
  void on_data_available(fdds::DataReader* r) override {
    msg::Message m;
    bool valid = false;
    while (ops.take(*r, m, valid))
      if (valid) owner.push(index, m);
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    matched = s.current_count;
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    matched = s.current_count;
  }
  NamedTopicEndpoints& owner;
  std::size_t index;
  const TypeOps& ops;
  fdds::Topic* topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  std::atomic<int> matched{0};
};

}  // namespace detail

NamedTopicEndpoints::NamedTopicEndpoints(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics,
                                         bool readers, const std::string& participant_name)
    : cfg_(cfg), topics_(topics) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(cfg.domain_id),
                                             dds::participant_qos(cfg, participant_name));
  if (!participant_) throw std::runtime_error("cannot create a participant on domain " + std::to_string(cfg.domain_id));
  fdds::Publisher* pub = readers ? nullptr : participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = readers ? participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT) : nullptr;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const msg::Topic type = topics[i].type;
    auto ep = std::make_unique<detail::NamedEndpoint>(*this, i, detail::type_ops(type));
    fdds::TypeSupport ts(ep->ops.new_type());
    ts.register_type(participant_);  // again for every topic of a type: a no-op
    ep->topic = participant_->create_topic(topics[i].name, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (ep->topic == nullptr) throw std::runtime_error("cannot create topic " + topics[i].name);
    if (readers) {
      fdds::StatusMask mask = fdds::StatusMask::subscription_matched();
      mask << fdds::StatusMask::data_available();
      ep->reader = sub->create_datareader(ep->topic, dds::reader_qos(type), ep.get(), mask);
    } else {
      ep->writer = pub->create_datawriter(ep->topic, dds::writer_qos(type, cfg.timeout_s), ep.get(),
                                          fdds::StatusMask::publication_matched());
    }
    if (!ep->reader && !ep->writer) throw std::runtime_error("cannot create the endpoint of " + topics[i].name);
    endpoints_.push_back(std::move(ep));
  }
}

NamedTopicEndpoints::~NamedTopicEndpoints() {
  flush(cfg_.timeout_s);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void NamedTopicEndpoints::write(std::size_t i, const msg::Message& m) {
  detail::NamedEndpoint& ep = *endpoints_.at(i);
  if (!ep.writer || !ep.ops.write(*ep.writer, m))
    throw std::runtime_error("write on " + topics_[i].name + " failed (history full for longer than " +
                             std::to_string(cfg_.timeout_s) + " s?)");
}

void NamedTopicEndpoints::push(std::size_t i, msg::Message m) {
  {
    std::lock_guard<std::mutex> lk(mutex_);
    queue_.emplace_back(i, std::move(m));
  }
  arrived_.notify_one();
}

bool NamedTopicEndpoints::take(std::pair<std::size_t, msg::Message>& out, double timeout_s) {
  std::unique_lock<std::mutex> lk(mutex_);
  if (!arrived_.wait_for(lk, std::chrono::duration<double>(timeout_s), [this] { return !queue_.empty(); }))
    return false;
  out = std::move(queue_.front());
  queue_.pop_front();
  return true;
}

std::size_t NamedTopicEndpoints::pending() const {
  std::lock_guard<std::mutex> lk(mutex_);
  return queue_.size();
}

int NamedTopicEndpoints::matched(std::size_t i) const { return endpoints_.at(i)->matched; }

bool NamedTopicEndpoints::flush(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool ok = true;
  for (auto& ep : endpoints_) {
    if (!ep->writer) continue;
    const double left = std::max(0.0, std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
    eprosima::fastrtps::Duration_t d(static_cast<int32_t>(left), static_cast<uint32_t>((left - static_cast<int32_t>(left)) * 1e9));
    ok = ep->writer->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK && ok;
  }
  return ok;
}

}  // namespace gnc::recorder
