#include "gnc/dds/dds_bus.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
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
#include "gnc/dds/participant.hpp"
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
    match(s.last_subscription_handle, s.current_count_change, remote_readers);
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    match(s.last_publication_handle, s.current_count_change, remote_writers);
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
      const GuidPrefix writer = prefix_of(info.sample_identity.writer_guid().guidPrefix);
      if (m && writer != bus.own_prefix_) bus.receive(std::move(*m), writer);
    }
  }

  // The remote endpoints matched with this topic's writer (readers) or reader (writers).
  void match(const rtps::InstanceHandle_t& h, int change, std::set<rtps::GUID_t>& remote) {
    const rtps::GUID_t guid = rtps::iHandle2GUID(h);
    if (prefix_of(guid.guidPrefix) == bus.own_prefix_) return;
    std::lock_guard<std::mutex> lk(bus.mutex_);
    if (change > 0) remote.insert(guid);
    if (change < 0) remote.erase(guid);
    bus.matched_.notify_all();
  }

  // With bus.mutex_ held: how many of `remote` count (without a launch: every endpoint; in a
  // launch: the participants whose roles read (readers) or write (writers) the topic, each once).
  int trusted_count(const std::set<rtps::GUID_t>& remote, bool readers) const {
    if (!bus.cfg_.launch) return static_cast<int>(remote.size());
    std::set<GuidPrefix> who;
    for (const rtps::GUID_t& g : remote)
      if (bus.counts(prefix_of(g.guidPrefix), topic, readers)) who.insert(prefix_of(g.guidPrefix));
    return static_cast<int>(who.size());
  }

  DdsBus& bus;
  const msg::Topic topic;
  const TopicOps& ops;
  fdds::Topic* dds_topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  std::set<rtps::GUID_t> remote_readers;  // guarded by bus.mutex_
  std::set<rtps::GUID_t> remote_writers;
};

// The participant's listener: discovery of remote participants and of their endpoints, and
// DDS-Security's refusals. No status mask is given for it, so the endpoints' own listeners keep
// receiving their events.
struct ParticipantWatch final : public fdds::DomainParticipantListener {
  explicit ParticipantWatch(DdsBus& b) : bus(b) {}

  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    using S = rtps::ParticipantDiscoveryInfo;
    const bool gone = info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT;
    bus.discovered(prefix_of(info.info.m_guid.guidPrefix), info.info.m_participantName.to_string(),
                   info.info.m_userData.data_vec(), gone);
  }
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    bus.discovered_endpoint(prefix_of(info.info.guid().guidPrefix), info.info.topicName().to_string(), true);
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    bus.discovered_endpoint(prefix_of(info.info.guid().guidPrefix), info.info.topicName().to_string(), false);
  }
  // DDS-Security: a remote participant that failed authentication.
  void onParticipantAuthentication(fdds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT)
      return bus.authenticated(prefix_of(info.guid.guidPrefix));
    std::ostringstream guid;
    guid << info.guid.guidPrefix;
    note_refused(guid.str(), "failed authentication (no identity, or one the CA did not issue)");
  }

  DdsBus& bus;
};

}  // namespace detail

using detail::dds_duration;
using detail::steady_duration;

DdsBus::DdsBus(const DdsConfig& cfg, const std::string& name)
    : cfg_(cfg), name_(name), watch_(std::make_unique<detail::ParticipantWatch>(*this)) {
  detail::install_log_consumers();
  participant_ = create_participant(cfg, name, watch_.get());  // validates cfg
  if (participant_ == nullptr) {
    throw std::runtime_error("gnc::dds::DdsBus: cannot create a participant on domain " +
                             std::to_string(cfg.domain_id) +
                             (cfg.security ? " with the DDS-Security identity '" + cfg.security->identity +
                                                 "' (certificate, key, governance or permissions rejected: "
                                                 "see Fast DDS's message above)"
                                           : std::string()));
  }
  {
    std::lock_guard<std::mutex> lk(mutex_);
    own_prefix_ = detail::prefix_of(participant_->guid().guidPrefix);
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

bool DdsBus::trusted(const GuidPrefix& who) const {
  if (!cfg_.launch) return true;
  const auto it = peers_.find(who);
  return it != peers_.end() && (it->second.identity.kind == PeerIdentity::Kind::Member ||
                                it->second.identity.kind == PeerIdentity::Kind::External);
}

bool DdsBus::counts(const GuidPrefix& who, msg::Topic t, bool reader) const {
  if (!trusted(who)) return false;
  const PeerIdentity& id = peers_.at(who).identity;
  if (reader && id.kind == PeerIdentity::Kind::Member && id.roles.empty()) return true;  // the recorder
  const std::set<msg::NodeId>& wanted = (reader ? cfg_.launch->subscribers : cfg_.launch->publishers)[static_cast<int>(t)];
  for (msg::NodeId r : id.roles)
    if (wanted.count(r)) return true;
  return false;
}

void DdsBus::settle(const GuidPrefix& who, Peer& p) {
  PeerIdentity& id = p.identity;
  if (id.kind == PeerIdentity::Kind::Claimant) {
    id.why.clear();
    for (msg::NodeId r : id.roles)
      if (!cfg_.launch->external.count(r)) id.why = std::string(msg::node_name(r)) + " is not an external role of this launch";
    for (const auto& [guid, other] : peers_)
      for (msg::NodeId r : id.roles)
        if (id.why.empty() && guid != who && other.identity.kind == PeerIdentity::Kind::External && other.identity.roles.count(r))
          id.why = std::string(msg::node_name(r)) + " is taken by participant " + guid_text(guid);
    if (id.why.empty() && cfg_.launch->external_needs_authentication && !authenticated_.count(who))
      id.why = "not authenticated by DDS-Security";
    if (id.why.empty()) id.kind = PeerIdentity::Kind::External;
  }
  if (!trusted(who)) return;
  for (msg::Message& m : p.held) {  // its held samples are its own after all
    if (admits(*cfg_.launch, m, id.roles)) {
      queue_.push_back(std::move(m));
    } else {
      refuse(who, p, m);
    }
  }
  p.held.clear();
}

void DdsBus::authenticated(const GuidPrefix& who) {
  if (!cfg_.launch) return;
  {
    std::lock_guard<std::mutex> lk(mutex_);
    authenticated_.insert(who);
    const auto it = peers_.find(who);
    if (it != peers_.end()) settle(who, it->second);
  }
  arrived_.notify_all();
  matched_.notify_all();
}

void DdsBus::refuse(const GuidPrefix& who, Peer& p, const msg::Message& m) {
  ++p.refused;
  if (!p.reported.insert(msg::topic_of(m)).second) return;
  std::fprintf(stderr,
               "%s: refused a sample of %s from participant %s \"%s\" (%s); further ones are counted, not printed\n",
               name_.c_str(), msg::topic_name(msg::topic_of(m)), guid_text(who).c_str(), p.name.c_str(),
               p.identity.kind == PeerIdentity::Kind::Member
                   ? ("a " + p.identity.text() + " whose roles do not send it").c_str()
                   : p.identity.text().c_str());
}

void DdsBus::receive(msg::Message m, const GuidPrefix& writer) {
  if (!cfg_.launch) return push(std::move(m));
  {
    std::lock_guard<std::mutex> lk(mutex_);
    Peer& p = peers_[writer];  // discovery announces a participant before its endpoints match
    switch (p.identity.kind) {
      case PeerIdentity::Kind::Member:
      case PeerIdentity::Kind::External:
        if (!admits(*cfg_.launch, m, p.identity.roles)) return refuse(writer, p, m);
        queue_.push_back(std::move(m));
        break;
      case PeerIdentity::Kind::Unverified:
      case PeerIdentity::Kind::Claimant:
        if (p.held.size() >= kHeldSamples) return refuse(writer, p, m);
        p.held.push_back(std::move(m));
        return;
      default:
        return refuse(writer, p, m);
    }
  }
  arrived_.notify_one();
}

void DdsBus::discovered(const GuidPrefix& who, const std::string& name, const std::vector<std::uint8_t>& user_data,
                        bool gone) {
  if (!cfg_.launch) return;
  {
    std::lock_guard<std::mutex> lk(mutex_);
    Peer& p = peers_[who];
    p.name = name;
    if (gone) {
      for (const msg::Message& m : p.held) refuse(who, p, m);
      p.held.clear();
    } else {
      p.identity = read_identity(cfg_.launch->key, user_data, who);
      settle(who, p);
    }
  }
  arrived_.notify_all();
  matched_.notify_all();  // its endpoints may count now
}

void DdsBus::discovered_endpoint(const GuidPrefix& who, const std::string& topic, bool writer) {
  if (!cfg_.launch || who == own_prefix_) return;
  std::lock_guard<std::mutex> lk(mutex_);
  Peer& p = peers_[who];
  (writer ? p.writes : p.reads).insert(topic);
}

std::vector<ForeignParticipant> DdsBus::foreign_participants() const {
  std::vector<ForeignParticipant> out;
  std::lock_guard<std::mutex> lk(mutex_);
  for (const auto& [guid, p] : peers_) {
    if (p.identity.kind == PeerIdentity::Kind::Member || p.identity.kind == PeerIdentity::Kind::External) continue;
    out.push_back({guid_text(guid), p.name, p.identity.text(), p.writes, p.reads, p.refused + p.held.size()});
  }
  return out;
}

std::vector<ForeignParticipant> DdsBus::external_participants() const {
  std::vector<ForeignParticipant> out;
  std::lock_guard<std::mutex> lk(mutex_);
  for (const auto& [guid, p] : peers_)
    if (p.identity.kind == PeerIdentity::Kind::External)
      out.push_back({guid_text(guid), p.name, p.identity.text(), p.writes, p.reads, p.refused});
  return out;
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
      if (ep->writer != nullptr && ep->trusted_count(ep->remote_readers, true) < n) return false;
      if (ep->reader != nullptr && ep->trusted_count(ep->remote_writers, false) < n) return false;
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
  return ep ? ep->trusted_count(ep->remote_readers, true) : 0;
}

int DdsBus::matched_writers(msg::Topic t) const {
  const auto& ep = topics_.at(static_cast<std::size_t>(t));
  std::lock_guard<std::mutex> lk(mutex_);
  return ep ? ep->trusted_count(ep->remote_writers, false) : 0;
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
