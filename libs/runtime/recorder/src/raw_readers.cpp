#include "raw_readers.hpp"

#include <atomic>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "gnc/dds/participant.hpp"
#include "gnc/dds/topic_qos.hpp"
#include "gnc/dds/topic_types.hpp"
#include "type_ops.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace gnc::recorder::detail {
namespace {

struct RawData {
  std::vector<std::uint8_t> bytes;
};
FASTDDS_SEQUENCE(RawDataSeq, RawData);

// A reader-side type named after a project type: the payload's bytes are copied as they are.
class RawType final : public fdds::TopicDataType {
 public:
  explicit RawType(msg::Topic t) {
    setName(dds::type_name(t));
    const std::unique_ptr<fdds::TopicDataType> generated(type_ops(t).new_type());
    m_typeSize = generated->m_typeSize;
    m_isGetKeyDefined = false;  // every project topic is keyless
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }
  bool serialize(void*, rtps::SerializedPayload_t*) override { return false; }  // never written
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<RawData*>(data)->bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<uint32_t>(static_cast<RawData*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawData(); }
  void deleteData(void* data) override { delete static_cast<RawData*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

std::uint64_t ns(const rtps::Time_t& t) { return static_cast<std::uint64_t>(t.to_ns()); }

fdds::DomainParticipantQos recorder_qos(const dds::DdsConfig& cfg, const RawReaderSettings& s) {
  fdds::DomainParticipantQos qos = dds::participant_qos(cfg, "gnc-recorder");
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(s.lease_s);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(s.lease_s / 4.0);
  return qos;
}

fdds::DataReaderQos raw_reader_qos(msg::Topic t) {
  fdds::DataReaderQos q = dds::reader_qos(t);
  // Acknowledge every accepted sample, so that no writer blocks on the recorder (header).
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  return q;
}

}  // namespace

struct RawReaders::Endpoint final : fdds::DataReaderListener {
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
    matched = s.current_count;
  }
  fdds::Topic* topic = nullptr;
  fdds::DataReader* reader = nullptr;
  std::atomic<int> matched{0};
  std::map<rtps::GUID_t, std::uint64_t> last_sequence;  // per writer
  std::uint64_t lost = 0;
};

RawReaders::RawReaders(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics, const RawReaderSettings& s) {
  // A launch's recorder (cfg.launch) announces its launch identity: the nodes count its readers.
  participant_ = dds::create_participant(cfg, recorder_qos(cfg, s), nullptr);
  if (!participant_) throw std::runtime_error("cannot create a participant on domain " + std::to_string(cfg.domain_id));
  fdds::Subscriber* sub = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  std::map<std::string, fdds::TypeSupport> types;
  for (const NamedTopic& t : topics) {
    auto [it, fresh] = types.emplace(dds::type_name(t.type), fdds::TypeSupport(new RawType(t.type)));
    if (fresh && it->second.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("cannot register type ") + it->first);
    auto ep = std::make_unique<Endpoint>();
    ep->topic = participant_->create_topic(t.name, it->first, fdds::TOPIC_QOS_DEFAULT);
    if (!ep->topic) throw std::runtime_error("cannot create topic " + t.name);
    ep->reader = sub->create_datareader(ep->topic, raw_reader_qos(t.type), ep.get(),
                                        fdds::StatusMask::subscription_matched());
    if (!ep->reader) throw std::runtime_error("cannot create the reader of " + t.name);
    endpoints_.push_back(std::move(ep));
  }
}

RawReaders::~RawReaders() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::size_t RawReaders::take(std::vector<RawSample>& out) {
  const std::size_t before = out.size();
  for (std::size_t i = 0; i < endpoints_.size(); ++i) {
    Endpoint& ep = *endpoints_[i];
    RawDataSeq data;
    fdds::SampleInfoSeq infos;
    // Asks for the samples the reader can deliver (its unread count), no more: a take() that
    // finds fewer walks on through every sample the reader holds behind a gap in a writer's
    // sequence (received, deliverable once the writer repairs the gap), at a system call each in
    // Fast DDS 2.9 (docs/recording.md), and the recorder polls often.
    for (std::uint64_t unread; (unread = ep.reader->get_unread_count()) > 0;) {
      const auto n = static_cast<std::int32_t>(std::min<std::uint64_t>(unread, std::numeric_limits<std::int32_t>::max()));
      if (ep.reader->take(data, infos, n) != ReturnCode_t::RETCODE_OK) break;
      for (fdds::LoanableCollection::size_type k = 0; k < infos.length(); ++k) {
        const fdds::SampleInfo& info = infos[k];
        if (!info.valid_data) continue;
        const std::uint64_t seq = info.sample_identity.sequence_number().to64long();
        auto [last, first] = ep.last_sequence.emplace(info.sample_identity.writer_guid(), seq);
        if (!first) {
          if (seq > last->second + 1) ep.lost += seq - last->second - 1;
          last->second = seq;
        }
        out.push_back({i, std::move(data[k].bytes), ns(info.reception_timestamp), ns(info.source_timestamp)});
      }
      ep.reader->return_loan(data, infos);
    }
  }
  return out.size() - before;
}

int RawReaders::matched(std::size_t i) const { return endpoints_.at(i)->matched; }

int RawReaders::matched_total() const {
  int n = 0;
  for (const auto& ep : endpoints_) n += ep->matched;
  return n;
}

std::uint64_t RawReaders::lost() const {
  std::uint64_t n = 0;
  for (const auto& ep : endpoints_) n += ep->lost;
  return n;
}

}  // namespace gnc::recorder::detail
