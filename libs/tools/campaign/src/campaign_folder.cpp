#include "gnc/campaign/campaign_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gnc/campaign/runner.hpp"

namespace gnc::campaign {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "gnc mc campaign folder 1";

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::invalid_argument(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

size_t indent(const std::string& line) { return line.find_first_not_of(' ') == std::string::npos ? 0 : line.find_first_not_of(' '); }

// The dotted key of line i of a YAML dump (its parents by indentation), e.g. atmosphere.blend.
std::string yaml_key(const std::vector<std::string>& lines, size_t i) {
  auto key_of = [](const std::string& l) {
    const std::string t = l.substr(indent(l));
    const size_t colon = t.find(':');
    return colon == std::string::npos || t.rfind("- ", 0) == 0 ? std::string() : t.substr(0, colon);
  };
  std::string key = key_of(lines[i]);
  if (key.empty()) return {};
  size_t level = indent(lines[i]);
  for (size_t j = i; j-- > 0 && level > 0;) {
    if (lines[j].find_first_not_of(' ') == std::string::npos || indent(lines[j]) >= level) continue;
    const std::string parent = key_of(lines[j]);
    if (parent.empty()) return {};
    key = parent + "." + key;
    level = indent(lines[j]);
  }
  return key;
}

std::string value_of(const std::string& line) {
  const size_t colon = line.find(':');
  std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
  v.erase(0, v.find_first_not_of(' '));
  return v.empty() ? "(a section)" : v;
}

std::string scenario_difference(const std::string& folder, const std::string& here) {
  const std::vector<std::string> a = split_lines(folder), b = split_lines(here);
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size() && i < b.size() && a[i] == b[i]) continue;
    if (i >= a.size()) return "scenario: line " + std::to_string(i + 1) + " '" + b[i] + "' only here";
    if (i >= b.size()) return "scenario: line " + std::to_string(i + 1) + " '" + a[i] + "' only in the folder";
    const std::string ka = yaml_key(a, i), kb = yaml_key(b, i);
    if (!ka.empty() && ka == kb)
      return "scenario: " + ka + " is " + value_of(a[i]) + " in the folder, " + value_of(b[i]) + " here";
    return "scenario: line " + std::to_string(i + 1) + " is '" + a[i] + "' in the folder, '" + b[i] + "' here";
  }
  return {};
}

std::string columns_difference(const std::string& folder, const std::string& here) {
  const std::vector<std::string> a = split(folder, ','), b = split(here, ',');
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(none)", y = i < b.size() ? b[i] : "(none)";
    if (x != y)
      return "cases.csv columns: column " + std::to_string(i + 1) + " is " + x + " in the folder, " + y +
             " in this version";
  }
  return {};
}

// Text up to and including its last newline; counts a cut-off last line.
std::string whole_lines(const std::string& text, int& torn) {
  const size_t nl = text.rfind('\n');
  const std::string whole = nl == std::string::npos ? std::string() : text.substr(0, nl + 1);
  if (whole.size() != text.size()) ++torn;
  return whole;
}

}  // namespace

std::vector<uint64_t> CampaignPlan::case_list() const {
  if (only_case) return {*only_case};
  return shard_cases(cases, shard, shards);
}

bool CampaignPlan::contains(uint64_t k) const {
  if (only_case) return k == *only_case;
  return k < cases && k % shards == shard;
}

std::string CampaignPlan::text() const {
  if (only_case) return "--case " + std::to_string(*only_case);
  std::string t = "--cases " + std::to_string(cases);
  if (shards != 1) t += " --shard " + std::to_string(shard) + "/" + std::to_string(shards);
  return t;
}

CampaignIdentity make_identity(const std::string& scenario_dump, uint64_t seed, const std::vector<std::string>& modes) {
  CampaignIdentity id;
  id.version = GNC_VERSION;
  id.columns = csv_header();
  id.columns.pop_back();  // the newline
  id.scenario = scenario_dump;
  id.seed = seed;
  id.modes = modes;
  return id;
}

std::string manifest_json(const CampaignManifest& m) {
  nlohmann::ordered_json plan;
  if (m.plan.only_case) {
    plan["case"] = *m.plan.only_case;
  } else {
    plan["cases"] = m.plan.cases;
    plan["shard"] = std::to_string(m.plan.shard) + "/" + std::to_string(m.plan.shards);
  }
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = m.identity.version;
  j["seed"] = m.identity.seed;
  j["modes"] = m.identity.modes;
  j["plan"] = plan;
  j["columns"] = m.identity.columns;
  j["scenario"] = m.identity.scenario;
  return j.dump(2) + "\n";
}

CampaignManifest parse_manifest(const std::string& text, const std::string& file_name) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format").get<std::string>() != kFormat)
      throw std::invalid_argument(file_name + ": format '" + j.at("format").get<std::string>() + "', expected '" +
                                  kFormat + "'");
    CampaignManifest m;
    m.identity.version = j.at("version").get<std::string>();
    m.identity.seed = j.at("seed").get<uint64_t>();
    m.identity.modes = j.at("modes").get<std::vector<std::string>>();
    m.identity.columns = j.at("columns").get<std::string>();
    m.identity.scenario = j.at("scenario").get<std::string>();
    const nlohmann::json& p = j.at("plan");
    if (p.contains("case")) {
      m.plan.only_case = p.at("case").get<uint64_t>();
    } else {
      m.plan.cases = p.at("cases").get<uint64_t>();
      const std::string shard = p.at("shard").get<std::string>();
      char tail = 0;
      unsigned long long i = 0, n = 0;
      if (std::sscanf(shard.c_str(), "%llu/%llu%c", &i, &n, &tail) != 2 || n == 0 || i >= n)
        throw std::invalid_argument(file_name + ": plan.shard: expected I/N with I < N, got '" + shard + "'");
      m.plan.shard = i;
      m.plan.shards = n;
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file_name + ": " + e.what());
  }
}

std::string first_difference(const CampaignIdentity& folder, const CampaignIdentity& here) {
  if (folder.version != here.version)
    return "version: " + folder.version + " in the folder, " + here.version + " here";
  if (folder.columns != here.columns) return columns_difference(folder.columns, here.columns);
  if (folder.seed != here.seed)
    return "seed: " + std::to_string(folder.seed) + " in the folder, " + std::to_string(here.seed) + " here";
  if (folder.modes != here.modes)
    return "modes: " + join(folder.modes, ",") + " in the folder, " + join(here.modes, ",") + " here";
  return scenario_difference(folder.scenario, here.scenario);
}

CampaignFolder read_campaign_folder(const std::string& dir) {
  CampaignFolder f;
  const fs::path d(dir);
  if (fs::exists(d / kManifestFile))
    f.manifest = parse_manifest(read_text(d / kManifestFile), (d / kManifestFile).string());
  if (fs::exists(d / "cases.csv")) {
    const std::string text = whole_lines(read_text(d / "cases.csv"), f.torn_lines);
    if (!text.empty()) f.rows = parse_cases_csv(text, (d / "cases.csv").string());
  }
  std::set<RunKey> completed;
  std::set<RunKey> seen;
  for (const CaseRow& r : f.rows) {
    if (!seen.insert({r.index, r.mode}).second)
      throw std::invalid_argument((d / "cases.csv").string() + ": case " + std::to_string(r.index) + " (" + r.mode +
                                  ") appears twice");
    if (r.completed) completed.insert({r.index, r.mode});
  }
  if (fs::exists(d / "histories.csv")) {
    int torn = 0;  // a history cut short has no row: it is dropped below
    const std::string text = whole_lines(read_text(d / "histories.csv"), torn);
    if (!text.empty())
      for (History& h : parse_histories_csv(text, (d / "histories.csv").string()))
        if (completed.count({h.index, h.mode})) f.histories.push_back(std::move(h));
  }
  return f;
}

Resume resume_folder(const std::string& dir, const CampaignManifest& here, uint64_t histories) {
  Resume r;
  CampaignFolder f = read_campaign_folder(dir);
  if (!f.manifest) {
    if (!f.rows.empty() || fs::exists(fs::path(dir) / "cases.csv"))
      throw std::invalid_argument(dir + ": holds a cases.csv but no " + kManifestFile +
                                  " (not a campaign folder of this version): choose another --out");
    return r;
  }
  const std::string diff = first_difference(f.manifest->identity, here.identity);
  if (!diff.empty())
    throw std::invalid_argument(dir + ": holds another campaign (" + diff + "): choose another --out");
  for (const CaseRow& row : f.rows)
    if (!here.plan.contains(row.index) ||
        std::find(here.identity.modes.begin(), here.identity.modes.end(), row.mode) == here.identity.modes.end())
      throw std::invalid_argument(dir + ": holds case " + std::to_string(row.index) + " (" + row.mode +
                                  "), which " + here.plan.text() + " does not run: choose another --out");
  std::set<RunKey> with_history;
  for (const History& h : f.histories) with_history.insert({h.index, h.mode});
  std::set<RunKey> kept;
  for (CaseRow& row : f.rows) {
    if (!row.completed) {
      ++r.failed;
    } else if (row.index < histories && !with_history.count({row.index, row.mode})) {
      ++r.no_history;
    } else {
      kept.insert({row.index, row.mode});
      r.kept.push_back(std::move(row));
    }
  }
  for (History& h : f.histories)
    if (h.index < histories && kept.count({h.index, h.mode})) r.kept_histories.push_back(std::move(h));
  r.torn_lines = f.torn_lines;
  return r;
}

FolderLock::FolderLock(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::invalid_argument(dir + ": cannot create the folder: " + ec.message());
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw std::invalid_argument(dir + ": cannot open: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::invalid_argument(dir + ": another gnc mc is writing this folder");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<RunKey> missing_runs(const CampaignPlan& plan, const std::vector<std::string>& modes,
                                 const std::vector<CaseRow>& rows) {
  std::set<RunKey> present;
  for (const CaseRow& r : rows) present.insert({r.index, r.mode});
  std::vector<RunKey> out;
  for (uint64_t k : plan.case_list())
    for (const std::string& m : modes)
      if (!present.count({k, m})) out.push_back({k, m});
  return out;
}

std::string runs_text(const std::vector<RunKey>& runs, size_t show) {
  std::map<uint64_t, std::vector<std::string>> by_case;
  std::vector<uint64_t> order;
  std::set<std::string> all_modes;
  for (const RunKey& r : runs) {
    if (!by_case.count(r.index)) order.push_back(r.index);
    by_case[r.index].push_back(r.mode);
    all_modes.insert(r.mode);
  }
  std::string out = order.size() == 1 ? "case " : "cases ";
  for (size_t i = 0; i < order.size() && i < show; ++i) {
    out += (i ? ", " : "") + std::to_string(order[i]);
    if (by_case[order[i]].size() != all_modes.size()) out += " (" + join(by_case[order[i]], ", ") + ")";
  }
  if (order.size() > show) out += " and " + std::to_string(order.size() - show) + " more";
  return out;
}

}  // namespace gnc::campaign
