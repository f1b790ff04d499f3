#include "gnc/dds/dds_bus.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "duration.hpp"
#include "gnc/dds/topic_qos.hpp"
#include "security_events.hpp"
#include "topic_ops.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace gnc::dds {
namespace detail {

// The DDS entities of one topic and the listener of its writer and reader.
struct TopicEndpoints final : public fdds::DataWriterListener, public fdds::DataReaderListener {
  TopicEndpoints(DdsBus& b, msg::Topic t) : bus(b), topic(t), ops(topic_ops(t)) {}

  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    count(s.last_subscription_handle, s.current_count_change, remote_readers);
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    count(s.last_publication_handle, s.current_count_change, remote_writers);
  }

  void on_data_available(fdds::DataReader* r) override {
    std::optional<msg::Message> m;
    fdds::SampleInfo info;
    for (;;) {
      try {
        if (!ops.take(*r, m, info)) break;
      } catch (const std::exception& e) {  // a sample gnc::msg cannot hold: report, drop
        std::fprintf(stderr, "gnc::dds::DdsBus: dropped a sample of %s: %s\n",
                     msg::topic_name(topic), e.what());
        continue;
      }
      // Own samples were delivered locally at publish().
      if (m && info.sample_identity.writer_guid().guidPrefix != own_prefix) bus.push(std::move(*m));
    }
  }

  void count(const rtps::InstanceHandle_t& h, int change, int& counter) {
    if (rtps::iHandle2GUID(h).guidPrefix == own_prefix) return;
    std::lock_guard<std::mutex> lk(bus.mutex_);
    counter += change;
    bus.matched_.notify_all();
  }

  DdsBus& bus;
  const msg::Topic topic;
  const TopicOps& ops;
  rtps::GuidPrefix_t own_prefix;
  fdds::Topic* dds_topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  int remote_readers = 0;  // guarded by bus.mutex_
  int remote_writers = 0;
};

// The participant's listener: what the participant learns about other participants. No status
// mask is given for it, so the endpoints' own listeners keep receiving their events.
struct ParticipantEvents final : public fdds::DomainParticipantListener {
  void onParticipantAuthentication(fdds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    note_refused(guid.str(), "failed authentication (no identity, or one the CA did not issue)");
  }
};

}  // namespace detail

using detail::dds_duration;
using detail::steady_duration;

DdsBus::DdsBus(const DdsConfig& cfg, const std::string& name)
    : cfg_(cfg), events_(std::make_unique<detail::ParticipantEvents>()) {
  detail::install_log_consumers();
  const fdds::DomainParticipantQos qos = participant_qos(cfg, name);  // validates cfg
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(cfg.domain_id), qos, events_.get(), fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error("gnc::dds::DdsBus: cannot create a participant on domain " +
                             std::to_string(cfg.domain_id) +
                             (cfg.security ? " with the DDS-Security identity '" + cfg.security->identity +
                                                 "' (certificate, key, governance or permissions rejected: "
                                                 "see Fast DDS's message above)"
                                           : std::string()));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw std::runtime_error("gnc::dds::DdsBus: cannot create the publisher and subscriber");
  }
}

DdsBus::~DdsBus() {
  flush(cfg_.timeout_s);
  for (auto& ep : topics_) {
    if (!ep) continue;
    if (ep->reader != nullptr) subscriber_->delete_datareader(ep->reader);
    if (ep->writer != nullptr) publisher_->delete_datawriter(ep->writer);
    participant_->delete_topic(ep->dds_topic);
  }
  participant_->delete_publisher(publisher_);
  participant_->delete_subscriber(subscriber_);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

detail::TopicEndpoints& DdsBus::endpoints(msg::Topic t) {
  auto& ep = topics_.at(static_cast<std::size_t>(t));
  if (ep) return *ep;
  auto fresh = std::make_unique<detail::TopicEndpoints>(*this, t);
  fresh->own_prefix = participant_->guid().guidPrefix;
  fdds::TypeSupport type(fresh->ops.new_type_support());
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("gnc::dds::DdsBus: cannot register type ") +
                             fresh->ops.type_name());
  }
  fresh->dds_topic =
      participant_->create_topic(msg::topic_name(t), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (fresh->dds_topic == nullptr) {
    throw std::runtime_error(std::string("gnc::dds::DdsBus: cannot create topic ") +
                             msg::topic_name(t));
  }
  ep = std::move(fresh);
  return *ep;
}

std::string DdsBus::denied_by_permissions() const {
  return cfg_.security ? " (not permitted to identity '" + cfg_.security->identity + "' by its permissions?)" : "";
}

void DdsBus::advertise(msg::Topic t) {
  detail::TopicEndpoints& ep = endpoints(t);
  if (ep.writer != nullptr) return;
  ep.writer = publisher_->create_datawriter(ep.dds_topic, writer_qos(t, cfg_.timeout_s), &ep,
                                            fdds::StatusMask::publication_matched());
  if (ep.writer == nullptr) {
    throw std::runtime_error(std::string("gnc::dds::DdsBus: cannot create the writer of ") + msg::topic_name(t) +
                             denied_by_permissions());
  }
}

void DdsBus::subscribe(msg::Topic t, bus::Handler h) {
  detail::TopicEndpoints& ep = endpoints(t);
  handlers_[static_cast<std::size_t>(t)].push_back(std::move(h));
  if (ep.reader != nullptr) return;
  fdds::StatusMask mask = fdds::StatusMask::subscription_matched();
  mask << fdds::StatusMask::data_available();
  ep.reader = subscriber_->create_datareader(ep.dds_topic, reader_qos(t), &ep, mask);
  if (ep.reader == nullptr) {
    throw std::runtime_error(std::string("gnc::dds::DdsBus: cannot create the reader of ") + msg::topic_name(t) +
                             denied_by_permissions());
  }
}

void DdsBus::publish(const msg::Message& m) {
  const msg::Topic t = msg::topic_of(m);
  advertise(t);
  if (!handlers_[m.index()].empty()) push(m);
  if (!topics_[m.index()]->ops.write(*topics_[m.index()]->writer, m)) {
    throw std::runtime_error(std::string("gnc::dds::DdsBus: write on ") + msg::topic_name(t) +
                             " failed (history full for longer than timeout_s = " +
                             std::to_string(cfg_.timeout_s) + " s?)");
  }
}

void DdsBus::push(msg::Message m) {
  {
    std::lock_guard<std::mutex> lk(mutex_);
    queue_.push_back(std::move(m));
  }
  arrived_.notify_one();
}

bool DdsBus::poll(double timeout_s) {
  std::unique_lock<std::mutex> lk(mutex_);
  if (!arrived_.wait_for(lk, steady_duration(timeout_s), [this] { return !queue_.empty(); })) {
    return false;
  }
  msg::Message m = std::move(queue_.front());
  queue_.pop_front();
  lk.unlock();
  // A copy, so that a handler may subscribe further handlers.
  const std::vector<bus::Handler> handlers = handlers_[m.index()];
  for (const bus::Handler& h : handlers) h(m);
  return true;
}

std::size_t DdsBus::pending() const {
  std::lock_guard<std::mutex> lk(mutex_);
  return queue_.size();
}

bool DdsBus::wait_matched(const std::vector<msg::Topic>& topics, int n, double timeout_s) {
  std::vector<const detail::TopicEndpoints*> eps;
  for (msg::Topic t : topics) {
    const auto& ep = topics_.at(static_cast<std::size_t>(t));
    if (!ep || (ep->writer == nullptr && ep->reader == nullptr)) {
      throw std::logic_error(std::string("gnc::dds::DdsBus::wait_matched: ") + msg::topic_name(t) +
                             " has neither a writer nor a reader");
    }
    eps.push_back(ep.get());
  }
  std::unique_lock<std::mutex> lk(mutex_);
  return matched_.wait_for(lk, steady_duration(timeout_s), [&] {
    for (const detail::TopicEndpoints* ep : eps) {
      if (ep->writer != nullptr && ep->remote_readers < n) return false;
      if (ep->reader != nullptr && ep->remote_writers < n) return false;
    }
    return true;
  });
}

std::string DdsBus::guid_prefix() const {
  std::ostringstream o;
  o << participant_->guid().guidPrefix;
  return o.str();
}

std::vector<RefusedParticipant> DdsBus::refused_participants() const {
  std::vector<RefusedParticipant> out;
  for (RefusedParticipant& r : detail::refused_in_process())
    if (r.guid_prefix != guid_prefix()) out.push_back(std::move(r));
  return out;
}

int DdsBus::matched_readers(msg::Topic t) const {
  const auto& ep = topics_.at(static_cast<std::size_t>(t));
  std::lock_guard<std::mutex> lk(mutex_);
  return ep ? ep->remote_readers : 0;
}

int DdsBus::matched_writers(msg::Topic t) const {
  const auto& ep = topics_.at(static_cast<std::size_t>(t));
  std::lock_guard<std::mutex> lk(mutex_);
  return ep ? ep->remote_writers : 0;
}

bool DdsBus::flush(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + steady_duration(timeout_s);
  bool ok = true;
  for (auto& ep : topics_) {
    if (!ep || ep->writer == nullptr) continue;
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    ok = ep->writer->wait_for_acknowledgments(dds_duration(left)) == ReturnCode_t::RETCODE_OK && ok;
  }
  return ok;
}

}  // namespace gnc::dds
