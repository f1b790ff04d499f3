#include "security_events.hpp"

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <cstring>
#include <memory>
#include <mutex>
#include <regex>

namespace fdds = eprosima::fastdds::dds;

namespace gnc::dds::detail {

namespace {

std::mutex g_mutex;
std::vector<RefusedParticipant> g_refused;  // guarded by g_mutex

struct SecurityErrors final : fdds::LogConsumer {
  void Consume(const fdds::Log::Entry& e) override {
    if (e.kind != fdds::Log::Kind::Error || !e.context.category || std::strcmp(e.context.category, "SECURITY") != 0)
      return;
    static const std::regex guid("[0-9a-f]{2}(\\.[0-9a-f]{2}){11}");
    std::smatch m;
    if (!std::regex_search(e.message, m, guid)) return;
    // The reason without Fast DDS's source location.
    std::string reason = e.message;
    const auto at = reason.find(" (./");
    if (at != std::string::npos) reason = reason.substr(0, at) + (reason.back() == ')' ? ")" : "");
    note_refused(m.str(), reason);
  }
};

}  // namespace

void install_log_consumers() {
  static std::once_flag once;
  std::call_once(once, [] {
    fdds::Log::ClearConsumers();
    auto err = std::make_unique<fdds::StdoutErrConsumer>();
    err->stderr_threshold(fdds::Log::Kind::Info);
    fdds::Log::RegisterConsumer(std::move(err));
    fdds::Log::RegisterConsumer(std::make_unique<SecurityErrors>());
  });
}

void note_refused(const std::string& guid_prefix, const std::string& reason) {
  std::lock_guard<std::mutex> lk(g_mutex);
  for (const RefusedParticipant& r : g_refused)
    if (r.guid_prefix == guid_prefix) return;
  g_refused.push_back({guid_prefix, reason});
}

std::vector<RefusedParticipant> refused_in_process() {
  fdds::Log::Flush();
  std::lock_guard<std::mutex> lk(g_mutex);
  return g_refused;
}

}  // namespace gnc::dds::detail
