#include "replay_test_util.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "gnc/dds/topic_types.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/recorder/mcap_sink.hpp"
#include "gnc/recorder/topic_selection.hpp"
#include "gnc/replay/message_fields.hpp"
#include "gnc/replay/scenario_source.hpp"
#include "gnc/scenario/dump.hpp"

namespace gnc_test {

TempDir::TempDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "gnc_replay_test_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string scenario_file(const std::string& name) { return std::string(GNC_SOURCE_DIR) + "/scenarios/" + name + ".yaml"; }

void record_in_process(const std::string& name, const std::vector<std::string>& overrides, const std::string& out) {
  TempDir dir;
  const gnc::replay::PreparedScenario p = gnc::replay::prepare_scenario(scenario_file(name), nullptr, overrides, dir.path());
  gnc::recorder::McapSink sink;
  sink.open(out, gnc::recorder::select_topics({}, ""), gnc::mcap::Compression::Zstd);
  sink.add_metadata(gnc::recorder::scenario_metadata(gnc::scenario::dump_scenario(p.scenario)));
  gnc::launch::run_in_process(p.scenario, &sink);
  sink.close();
}

long first_differing_tick(const gnc::replay::Recording& a, const gnc::replay::Recording& b, gnc::msg::Topic topic) {
  std::vector<const gnc::msg::Message*> x, y;
  for (const auto& m : a.messages)
    if (m.topic == topic) x.push_back(&m.value);
  for (const auto& m : b.messages)
    if (m.topic == topic) y.push_back(&m.value);
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (gnc::dds::serialize(*x[i]) != gnc::dds::serialize(*y[i])) return static_cast<long>(gnc::replay::tick_group(*x[i]));
  return x.size() == y.size() ? -2 : static_cast<long>(std::min(x.size(), y.size()));
}

}  // namespace gnc_test
