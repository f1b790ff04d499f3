#include "peer_report.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace gnc::launch::detail {

namespace {

template <class Writes, class Refused>
nlohmann::ordered_json entry(const std::string& guid, const std::string& name, const std::string& identity,
                             const Writes& writes, const Writes& reads, const Refused& refused) {
  return {{"guid", guid}, {"name", name}, {"identity", identity}, {"writes", writes}, {"reads", reads}, {"refused", refused}};
}

// Calls f(node, participant) for every participant listed under `list` in the nodes' reports
// (a report that does not parse: a node that died while writing it).
template <class F>
void for_each_reported(const std::string& dir, const char* list, F f) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (!report.is_object() || !report.contains(list) || !report[list].is_array()) continue;
    for (const auto& p : report[list]) f(e.path().stem().string(), p);
  }
}

}  // namespace

void write_peer_report(const std::string& dir, const std::string& node, const std::vector<dds::ForeignParticipant>& seen,
                       const std::vector<dds::ForeignParticipant>& external) {
  auto list = [](const std::vector<dds::ForeignParticipant>& v) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const dds::ForeignParticipant& p : v) all.push_back(entry(p.guid, p.name, p.identity, p.writes, p.reads, p.refused));
    return all;
  };
  const nlohmann::ordered_json report = {{"foreign", list(seen)}, {"external", list(external)}};
  std::ofstream(std::filesystem::path(dir) / (node + ".json")) << report.dump() << "\n";
}

nlohmann::ordered_json merge_peer_reports(const std::string& dir) {
  struct Merged {
    std::string name, identity;
    std::set<std::string> writes, reads;
    std::map<std::string, std::uint64_t> refused;
  };
  std::map<std::string, Merged> by_guid;
  for_each_reported(dir, "foreign", [&](const std::string& node, const nlohmann::json& p) {
    Merged& m = by_guid[p.value("guid", "")];
    m.name = p.value("name", "");
    m.identity = p.value("identity", "");
    for (const auto& t : p.value("writes", nlohmann::json::array())) m.writes.insert(t.get<std::string>());
    for (const auto& t : p.value("reads", nlohmann::json::array())) m.reads.insert(t.get<std::string>());
    const std::uint64_t n = p.value("refused", std::uint64_t{0});
    if (n > 0) m.refused[node] = n;
  });
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& [guid, m] : by_guid) out.push_back(entry(guid, m.name, m.identity, m.writes, m.reads, m.refused));
  return out;
}

nlohmann::ordered_json merge_external_reports(const std::string& dir) {
  struct Merged {
    std::string name, identity;
    std::set<std::string> admitted_by;
  };
  std::map<std::string, Merged> by_guid;
  for_each_reported(dir, "external", [&](const std::string& node, const nlohmann::json& p) {
    Merged& m = by_guid[p.value("guid", "")];
    m.name = p.value("name", "");
    m.identity = p.value("identity", "");
    m.admitted_by.insert(node);
  });
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& [guid, m] : by_guid)
    out.push_back({{"guid", guid}, {"name", m.name}, {"identity", m.identity}, {"admitted_by", m.admitted_by}});
  return out;
}

std::string foreign_lines(const nlohmann::ordered_json& foreign, int domain) {
  if (foreign.empty()) return {};
  std::string out = "  foreign    " + std::to_string(foreign.size()) + " participant" + (foreign.size() > 1 ? "s" : "") +
                    " on domain " + std::to_string(domain) + " not of this launch; none of their samples was accepted\n";
  for (const auto& p : foreign) {
    std::uint64_t refused = 0;
    for (const auto& [node, n] : p["refused"].items()) refused += n.get<std::uint64_t>();
    std::string writes;
    for (const auto& t : p["writes"]) writes += (writes.empty() ? "" : ", ") + t.get<std::string>();
    out += "             \"" + p["name"].get<std::string>() + "\" " + p["guid"].get<std::string>() + " (" +
           p["identity"].get<std::string>() + "): " + (writes.empty() ? "wrote nothing" : "wrote " + writes) + ", " +
           std::to_string(refused) + " samples refused\n";
  }
  return out;
}

}  // namespace gnc::launch::detail
