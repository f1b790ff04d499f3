// An external drag tracker in C++ on Fast DDS, built on nothing of this project but the types
// fastddsgen generates from idl/ (docs/topics.md, "Writing your own node"). It joins a launch
// started with `gnc launch SCENARIO --external drag_tracking` in the drag-tracking role and flies
// an open-loop bank law: a constant bank, or a schedule of [time_s, bank_deg] points linearly
// interpolated in NavEstimate.time_s and held beyond its ends, the law of the scenario key
// guidance.open_loop.bank_deg. A scenario with guidance.trajectory_update.mode open_loop and the
// same bank_deg flies this law in-process, and the two trajectory.csv files are equal byte for
// byte (tests/nodes/examples).
//
//   gnc-example-drag-tracker-fastdds --domain D --user-data TEXT (--bank-deg B | --schedule T:B,T:B,...)
//       [--every N] [--timeout S] [--ca F --certificate F --private-key F --governance F --permissions F]
//
// --user-data: what gnc launch printed ("gnc-external/1;id=...;roles=drag_tracking"); --every:
// a command every N ticks, held in between (simulation.rate_hz / guidance.tracking.rate_hz);
// the five files: the DDS-Security identity gnc launch printed for the role (secured runs).
// Exit: 0 after the RunResult, 2 bad arguments, 3 nothing arrived for --timeout seconds.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "BankCommandPubSubTypes.h"
#include "NavEstimatePubSubTypes.h"
#include "NodeStatusPubSubTypes.h"
#include "ReferenceTrajectoryPubSubTypes.h"
#include "RunResultPubSubTypes.h"
#include "TickPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

struct Options {
  int domain = -1;
  std::string user_data;
  std::vector<std::pair<double, double>> schedule;  // [time_s, bank_deg]; one point: a constant bank
  unsigned every = 1;
  double timeout_s = 30.0;
  std::string ca, certificate, private_key, governance, permissions;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "gnc-example-drag-tracker-fastdds: %s\n"
               "usage: gnc-example-drag-tracker-fastdds --domain D --user-data TEXT (--bank-deg B | --schedule T:B,...)\n"
               "       [--every N] [--timeout S] [--ca F --certificate F --private-key F --governance F --permissions F]\n",
               why.c_str());
  std::exit(2);
}

double number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) usage(what + ": not a number: " + text);
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--domain") o.domain = static_cast<int>(number(v, a));
    else if (a == "--user-data") o.user_data = v;
    else if (a == "--bank-deg") o.schedule = {{0.0, number(v, a)}};
    else if (a == "--schedule") {
      o.schedule.clear();
      std::size_t start = 0;
      while (start <= v.size()) {
        const std::size_t comma = std::min(v.find(',', start), v.size());
        const std::string point = v.substr(start, comma - start);
        const std::size_t colon = point.find(':');
        if (colon == std::string::npos) usage("--schedule: expected TIME_S:BANK_DEG, got " + point);
        o.schedule.emplace_back(number(point.substr(0, colon), a), number(point.substr(colon + 1), a));
        if (o.schedule.size() > 1 && !(o.schedule.back().first > o.schedule[o.schedule.size() - 2].first))
          usage("--schedule: times must increase");
        start = comma + 1;
      }
    } else if (a == "--every") o.every = static_cast<unsigned>(number(v, a));
    else if (a == "--timeout") o.timeout_s = number(v, a);
    else if (a == "--ca") o.ca = v;
    else if (a == "--certificate") o.certificate = v;
    else if (a == "--private-key") o.private_key = v;
    else if (a == "--governance") o.governance = v;
    else if (a == "--permissions") o.permissions = v;
    else usage("unknown option " + a);
  }
  if (o.domain < 0 || o.domain > 232) usage("--domain must be 0..232");
  if (o.user_data.empty()) usage("--user-data is required (gnc launch prints it)");
  if (o.schedule.empty()) usage("--bank-deg or --schedule is required");
  if (o.every == 0 || !(o.timeout_s > 0.0)) usage("--every and --timeout must be positive");
  const bool any = !(o.ca + o.certificate + o.private_key + o.governance + o.permissions).empty();
  if (any && (o.ca.empty() || o.certificate.empty() || o.private_key.empty() || o.governance.empty() ||
              o.permissions.empty()))
    usage("a DDS-Security identity needs all of --ca --certificate --private-key --governance --permissions");
  return o;
}

// The law: guidance.open_loop.bank_deg at time t [deg].
double bank_deg(const std::vector<std::pair<double, double>>& p, double t) {
  if (p.size() == 1 || t <= p.front().first) return p.front().second;
  if (t >= p.back().first) return p.back().second;
  std::size_t i = 1;
  while (p[i].first < t) ++i;
  const double w = (t - p[i - 1].first) / (p[i].first - p[i - 1].first);
  return p[i - 1].second + w * (p[i].second - p[i - 1].second);
}

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Loopback only (docs/topics.md, "Transport set-up"): no builtin transports, shared memory and
// UDPv4 on 127.0.0.1, discovery to 127.0.0.1 only, no multicast.
fdds::DomainParticipantQos participant_qos(const Options& o) {
  fdds::DomainParticipantQos q;
  q.name("gnc-example-drag-tracker-fastdds");
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {"127.0.0.1"};
  udp->maxInitialPeersRange = 16;
  q.transport().user_transports.push_back(udp);
  rtps::Locator_t loopback;
  rtps::IPLocator::setIPv4(loopback, "127.0.0.1");
  auto& b = q.wire_protocol().builtin;
  b.metatrafficUnicastLocatorList.clear();
  b.metatrafficMulticastLocatorList.clear();
  b.metatrafficUnicastLocatorList.push_back(loopback);
  b.initialPeersList.clear();
  b.initialPeersList.push_back(loopback);
  q.wire_protocol().default_unicast_locator_list.clear();
  q.wire_protocol().default_multicast_locator_list.clear();
  q.user_data().data_vec(std::vector<rtps::octet>(o.user_data.begin(), o.user_data.end()));
  if (!o.ca.empty()) {
    auto& p = q.properties().properties();
    const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
    p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    p.emplace_back(auth + "identity_ca", "file://" + o.ca);
    p.emplace_back(auth + "identity_certificate", "file://" + o.certificate);
    p.emplace_back(auth + "private_key", "file://" + o.private_key);
    p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    p.emplace_back(access + "permissions_ca", "file://" + o.ca);
    p.emplace_back(access + "governance", "file://" + o.governance);
    p.emplace_back(access + "permissions", "file://" + o.permissions);
    p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  return q;
}

// Plain CDR (XCDR1), stated: Fast DDS 2.9 keeps a reader's representation in its type consistency.
fdds::DataRepresentationQosPolicy& representation(fdds::DataWriterQos& q) { return q.representation(); }
fdds::DataRepresentationQosPolicy& representation(fdds::DataReaderQos& q) { return q.type_consistency().representation; }

// The QoS of docs/topics.md: RELIABLE; streams VOLATILE KEEP_ALL, references, statuses and
// results TRANSIENT_LOCAL KEEP_LAST; plain CDR (XCDR1).
template <typename Qos>
void topic_qos(Qos& q, bool stream, int depth) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = stream ? fdds::VOLATILE_DURABILITY_QOS : fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = stream ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_samples = depth;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().max_instances = 1;
  q.resource_limits().allocated_samples = depth < 100 ? depth : 100;
  representation(q).m_value = {fdds::XCDR_DATA_REPRESENTATION};
  q.data_sharing().off();
}

class Node {
 public:
  explicit Node(const Options& o) {
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(o.domain, participant_qos(o));
    if (participant_ == nullptr) fail("cannot create the participant (identity files rejected?)");
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    tick_ = reader<gnc::idl::TickPubSubType>("gnc/tick", true, 10000);
    nav_ = reader<gnc::idl::NavEstimatePubSubType>("gnc/nav_estimate", true, 10000);
    refs_ = reader<gnc::idl::ReferenceTrajectoryPubSubType>("gnc/reference_trajectory", false, 1000);
    result_ = reader<gnc::idl::RunResultPubSubType>("gnc/run_result", false, 16);
    command_ = writer<gnc::idl::BankCommandPubSubType>("gnc/bank_command", true, 10000, o.timeout_s);
    status_ = writer<gnc::idl::NodeStatusPubSubType>("gnc/node_status", false, 100, o.timeout_s);
  }
  ~Node() {
    if (participant_ == nullptr) return;
    for (fdds::DataWriter* w : {command_, status_})
      if (w) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  // Ready only once every peer endpoint is matched: a sample on a volatile topic written before
  // its reader matched never reaches it.
  bool wait_matched(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      fdds::SubscriptionMatchedStatus s;
      fdds::PublicationMatchedStatus p;
      bool all = true;
      for (fdds::DataReader* r : {tick_, nav_, refs_, result_}) {
        r->get_subscription_matched_status(s);
        all = all && s.current_count > 0;
      }
      for (fdds::DataWriter* w : {command_, status_}) {
        w->get_publication_matched_status(p);
        all = all && p.current_count > 0;
      }
      if (all) return true;
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  void status(gnc::idl::NodeState state) {
    gnc::idl::NodeStatus s;
    s.node(gnc::idl::NODE_ID_DRAG_TRACKING);
    s.state(state);
    status_->write(&s);
  }

  // The lockstep (docs/topics.md): exactly one BankCommand for tick k, after Tick k and
  // NavEstimate k; stop on the RunResult (or the final Tick).
  int fly(const Options& o) {
    std::map<std::uint32_t, gnc::idl::Tick> ticks;
    std::map<std::uint32_t, gnc::idl::NavEstimate> navs;
    std::uint32_t next = 0;
    gnc::idl::BankCommand held;
    auto last = std::chrono::steady_clock::now();
    for (;;) {
      bool got = false;
      fdds::SampleInfo info;
      gnc::idl::Tick t;
      while (tick_->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        got = true;
        if (t.final()) return 0;
        ticks[t.tick_number()] = t;
      }
      gnc::idl::NavEstimate n;
      while (nav_->take_next_sample(&n, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) got = true, navs[n.tick()] = n;
      gnc::idl::RunResult r;
      while (result_->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data) return 0;
      while (ticks.count(next) && navs.count(next)) {
        gnc::idl::BankCommand c = held;
        if (next % o.every == 0) {
          c = gnc::idl::BankCommand();
          c.bank_cmd_rad(bank_deg(o.schedule, navs[next].time_s()) * kDegToRad);
        }
        c.tick(next);
        c.time_s(ticks[next].time_s());
        held = c;
        if (!command_->write(&c)) fail("cannot write the BankCommand of tick " + std::to_string(next));
        ticks.erase(next);
        navs.erase(next);
        ++next;
      }
      const auto now = std::chrono::steady_clock::now();
      if (got) last = now;
      if (now - last > std::chrono::duration<double>(o.timeout_s)) {
        std::fprintf(stderr, "gnc-example-drag-tracker-fastdds: nothing arrived for %g s, waiting for tick %u\n",
                     o.timeout_s, next);
        return 3;
      }
      nav_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 10000000));
    }
  }

 private:
  [[noreturn]] static void fail(const std::string& why) {
    std::fprintf(stderr, "gnc-example-drag-tracker-fastdds: %s\n", why.c_str());
    std::exit(1);
  }

  template <typename PubSub>
  fdds::Topic* topic(const char* name) {
    fdds::TypeSupport type(new PubSub());
    type.register_type(participant_);
    fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) fail(std::string("cannot create topic ") + name);
    return t;
  }
  template <typename PubSub>
  fdds::DataReader* reader(const char* name, bool stream, int depth) {
    fdds::DataReaderQos q;
    topic_qos(q, stream, depth);
    fdds::DataReader* r = subscriber_->create_datareader(topic<PubSub>(name), q);
    if (r == nullptr) fail(std::string("cannot create the reader of ") + name + " (not permitted?)");
    return r;
  }
  template <typename PubSub>
  fdds::DataWriter* writer(const char* name, bool stream, int depth, double timeout_s) {
    fdds::DataWriterQos q;
    topic_qos(q, stream, depth);
    if (stream) q.resource_limits().allocated_samples = depth;
    q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(timeout_s);
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
    fdds::DataWriter* w = publisher_->create_datawriter(topic<PubSub>(name), q);
    if (w == nullptr) fail(std::string("cannot create the writer of ") + name + " (not permitted?)");
    return w;
  }

  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::DataReader *tick_ = nullptr, *nav_ = nullptr, *refs_ = nullptr, *result_ = nullptr;
  fdds::DataWriter *command_ = nullptr, *status_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Node node(o);
  if (!node.wait_matched(o.timeout_s)) {
    std::fprintf(stderr, "gnc-example-drag-tracker-fastdds: the launch's endpoints did not match within %g s\n",
                 o.timeout_s);
    return 3;
  }
  node.status(gnc::idl::NODE_STATE_READY);
  return node.fly(o);
}
