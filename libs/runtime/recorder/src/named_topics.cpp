#include "gnc/recorder/named_topics.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>

#include "gnc/dds/topic_qos.hpp"
#include "gnc/recorder/topic_selection.hpp"
#include "type_ops.hpp"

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

struct NamedWriter final : fdds::DataWriterListener {
  explicit NamedWriter(const TypeOps& t) : ops(t) {}
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    matched = s.current_count;
  }
  const TypeOps& ops;
  fdds::Topic* topic = nullptr;
  fdds::DataWriter* writer = nullptr;
  std::atomic<int> matched{0};
};

}  // namespace detail

NamedTopicWriters::NamedTopicWriters(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics,
                                     const std::string& participant_name)
    : cfg_(cfg), topics_(topics) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(cfg.domain_id),
                                             dds::participant_qos(cfg, participant_name));
  if (!participant_) throw std::runtime_error("cannot create a participant on domain " + std::to_string(cfg.domain_id));
  fdds::Publisher* pub = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  for (const NamedTopic& t : topics) {
    auto w = std::make_unique<detail::NamedWriter>(detail::type_ops(t.type));
    fdds::TypeSupport ts(w->ops.new_type());
    ts.register_type(participant_);  // again for every topic of a type: a no-op
    w->topic = participant_->create_topic(t.name, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (w->topic == nullptr) throw std::runtime_error("cannot create topic " + t.name);
    w->writer = pub->create_datawriter(w->topic, dds::writer_qos(t.type, cfg.timeout_s), w.get(),
                                       fdds::StatusMask::publication_matched());
    if (!w->writer) throw std::runtime_error("cannot create the writer of " + t.name);
    writers_.push_back(std::move(w));
  }
}

NamedTopicWriters::~NamedTopicWriters() {
  flush(cfg_.timeout_s);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void NamedTopicWriters::write(std::size_t i, const msg::Message& m) {
  detail::NamedWriter& w = *writers_.at(i);
  if (!w.ops.write(*w.writer, m))
    throw std::runtime_error("write on " + topics_[i].name + " failed (history full for longer than " +
                             std::to_string(cfg_.timeout_s) + " s?)");
}

int NamedTopicWriters::matched(std::size_t i) const { return writers_.at(i)->matched; }

bool NamedTopicWriters::flush(double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool ok = true;
  for (auto& w : writers_) {
    const double left = std::max(0.0, std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
    eprosima::fastrtps::Duration_t d(static_cast<int32_t>(left), static_cast<uint32_t>((left - static_cast<int32_t>(left)) * 1e9));
    ok = w->writer->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK && ok;
  }
  return ok;
}

}  // namespace gnc::recorder
