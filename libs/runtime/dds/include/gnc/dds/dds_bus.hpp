// The Bus over Fast DDS: one participant per process, one writer and one reader per topic
// used. Per-topic QoS: docs/topics.md (topic_qos.hpp).
//
// Writers are created by advertise() or, lazily, by the first publish(); readers by the first
// subscribe(). A node creates every endpoint it needs up front, then calls wait_matched()
// before it reports Ready: a sample written on a volatile topic before the remote reader is
// matched is never delivered to it.
//
// Delivery: samples from other participants are queued by Fast DDS's listener thread in one
// FIFO; poll() hands them to the handlers on the caller's thread, one at a time, in arrival
// order. The bus's own publications are delivered to its own subscribers exactly once,
// locally (queued in the same FIFO at publish()), never through DDS: the readers drop samples
// whose writer belongs to this participant.
//
// Launch members (cfg.launch, launch_identity.hpp): the participant announces its launch
// identity, and the bus admits a sample only from a member of its launch (or the process of the
// user's own admitted to an external role) whose roles publish the topic; matching counts
// participants, not endpoints, and only those whose roles read (for a writer) or write (for a
// reader) the topic, in wait_matched() and matched_readers()/matched_writers() (a stranger's
// reader, or a second reader of one participant, cannot make a node Ready). Samples of
// a participant that claims the launch but whose MAC does not check (yet) are held, up to
// kHeldSamples, until it checks. Everything else is refused (counted per participant, the
// first sample of each topic reported on stderr) and never reaches a handler; every other
// participant seen on the domain is listed by foreign_participants().
//
// Threads: every member function is called from the owner's thread (the node's loop); only
// the listeners run on Fast DDS's threads, and they touch nothing but the FIFO, the match sets
// and the table of remote participants.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gnc/bus/bus.hpp"
#include "gnc/dds/dds_config.hpp"
#include "gnc/dds/launch_identity.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
}  // namespace eprosima::fastdds::dds

namespace gnc::dds {

struct RefusedParticipant {
  std::string guid_prefix;  // as Fast DDS prints it ("01.0f.8b...")
  std::string reason;
};

namespace detail {
struct TopicEndpoints;
struct ParticipantWatch;
}

// A participant on the bus's domain that is not a member of its launch.
struct ForeignParticipant {
  std::string guid;      // guid_text of its prefix
  std::string name;      // its participant name, as announced
  std::string identity;  // PeerIdentity::text()
  std::set<std::string> writes, reads;  // topics of its endpoints
  std::uint64_t refused = 0;            // its samples refused by this bus
};

// Samples held per participant whose launch identity does not check yet.
inline constexpr std::size_t kHeldSamples = 1000;

class DdsBus final : public bus::Bus {
 public:
  // Creates the participant (participant_qos(cfg, name)); throws std::runtime_error on failure.
  explicit DdsBus(const DdsConfig& cfg, const std::string& name = "gnc");
  // Waits up to cfg.timeout_s for every writer's samples to be acknowledged, then deletes all
  // entities and the participant (which removes its shared-memory files).
  ~DdsBus() override;
  DdsBus(const DdsBus&) = delete;
  DdsBus& operator=(const DdsBus&) = delete;

  // Writes m to DDS and queues it for this bus's own subscribers of its topic (those
  // subscribed at the time of the call). Throws
  // std::runtime_error when the write fails (e.g. blocked longer than cfg.timeout_s).
  void publish(const msg::Message& m) override;
  void subscribe(msg::Topic t, bus::Handler h) override;
  void advertise(msg::Topic t);  // creates the topic's writer now

  // Dispatches the oldest queued message to the handlers of its topic and returns true, or
  // returns false when nothing arrives within timeout_s (0: do not wait).
  bool poll(double timeout_s);
  std::size_t pending() const;

  // Blocks until, for every topic in `topics`, this bus's writer (if any) is matched with at
  // least n readers of other participants and its reader (if any) with at least n writers of
  // other participants. Returns false on timeout. Throws std::logic_error for a topic with
  // neither writer nor reader.
  bool wait_matched(const std::vector<msg::Topic>& topics, int n, double timeout_s);
  // Remote endpoints currently matched with the topic's writer (readers) / reader (writers).
  int matched_readers(msg::Topic t) const;
  int matched_writers(msg::Topic t) const;

  // Waits until every sample written so far is acknowledged by all matched readers.
  bool flush(double timeout_s);

  int domain_id() const { return cfg_.domain_id; }
  std::string guid_prefix() const;  // this participant's, as Fast DDS prints it ("01.0f.8b...")

  // Remote participants DDS-Security refused in this process (no identity, another CA,
  // permissions that do not verify), in the order of refusal, each once. Empty without
  // cfg.security.
  std::vector<RefusedParticipant> refused_participants() const;

  // With cfg.launch: the participants seen on the domain that are not members of the launch
  // (empty without cfg.launch).
  std::vector<ForeignParticipant> foreign_participants() const;
  // With cfg.launch: the participants admitted to external roles (identity "external <roles>").
  std::vector<ForeignParticipant> external_participants() const;

 private:
  // A remote participant, as its discovery data and its samples showed it.
  struct Peer {
    PeerIdentity identity;
    std::string name;
    std::set<std::string> writes, reads;
    std::uint64_t refused = 0;
    std::set<msg::Topic> reported;     // topics whose refusal was printed
    std::deque<msg::Message> held;     // Unverified: samples waiting for the identity to check
  };

  detail::TopicEndpoints& endpoints(msg::Topic t);
  void push(msg::Message m);  // called by publish()
  std::string denied_by_permissions() const;  // what an endpoint-creation error adds
  // Called by the listeners (Fast DDS's threads).
  void receive(msg::Message m, const GuidPrefix& writer);
  void discovered(const GuidPrefix& who, const std::string& name, const std::vector<std::uint8_t>& user_data,
                  bool gone);
  void discovered_endpoint(const GuidPrefix& who, const std::string& topic, bool writer);
  void authenticated(const GuidPrefix& who);  // DDS-Security authenticated the participant
  // With mutex_ held: admits a Claimant to its external roles when it may have them, and moves
  // its held samples to the FIFO (or refuses them) once it is trusted.
  void settle(const GuidPrefix& who, Peer& p);
  // With mutex_ held: whether the participant's matched endpoint on t counts (trusted, and one of
  // its roles reads t, for a reader, or writes t, for a writer).
  bool counts(const GuidPrefix& who, msg::Topic t, bool reader) const;
  // With mutex_ held: whether the participant's endpoints and samples count (a launch member, or
  // anyone without cfg.launch).
  bool trusted(const GuidPrefix& who) const;
  void refuse(const GuidPrefix& who, Peer& p, const msg::Message& m);  // mutex_ held

  DdsConfig cfg_;
  std::string name_;
  GuidPrefix own_prefix_{};
  std::unique_ptr<detail::ParticipantWatch> watch_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::array<std::unique_ptr<detail::TopicEndpoints>, msg::kTopicCount> topics_;
  std::array<std::vector<bus::Handler>, msg::kTopicCount> handlers_;

  mutable std::mutex mutex_;  // guards queue_, peers_, the match sets, matched_ waits
  std::condition_variable arrived_;
  std::condition_variable matched_;
  std::deque<msg::Message> queue_;
  std::map<GuidPrefix, Peer> peers_;
  std::set<GuidPrefix> authenticated_;  // by DDS-Security (cfg.security)

  friend struct detail::TopicEndpoints;
  friend struct detail::ParticipantWatch;
};

}  // namespace gnc::dds
