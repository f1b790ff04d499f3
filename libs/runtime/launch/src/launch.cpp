#include "gnc/launch/launch.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "gnc/bridge/bridge_factory.hpp"
#include "gnc/launch/process_roles.hpp"
#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch_security.hpp"
#include "gnc/launch/output_dir.hpp"
#include "gnc/launch/supervisor.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/launch/result_table.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/nodes/shared_catalog.hpp"
#include "gnc/recorder/recorder.hpp"
#include "gnc/recorder/topic_selection.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/scenario_error.hpp"
#include "peer_report.hpp"

namespace gnc::launch {

namespace {

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
}

// summary.json = the deterministic summary plus transport, DDS-Security (distributed runs),
// node processes and the foreign participants seen on the domain (and, for a LEON2 guest, the
// bridge's link statistics: frames, drops, guest memory, round trips).
std::string full_summary(const std::string& core_json, const std::string& transport, const nlohmann::ordered_json& nodes,
                         const nlohmann::ordered_json& foreign, const std::string& leon2_link_json = {},
                         const nlohmann::ordered_json& security = {}) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(core_json);
  nlohmann::ordered_json out;
  out["transport"] = transport;
  if (!security.is_null()) out["security"] = security;
  out["nodes"] = nodes;
  out["foreign_participants"] = foreign;
  if (!leon2_link_json.empty()) out["leon2_link"] = nlohmann::ordered_json::parse(leon2_link_json);
  for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value();
  return out.dump(2) + "\n";
}

bool leon2_target(const scenario::Scenario& s) { return s.guidance.target == scenario::GuidanceTarget::Leon2Qemu; }

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// $GNC_BIN_DIR, else the folder of this executable.
std::string default_bin_dir() {
  if (const char* d = std::getenv("GNC_BIN_DIR"); d && *d) return d;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

// --record, else output.record relative to the output folder; empty: no recording.
std::string record_file(const LaunchOptions& o, const scenario::Scenario& s, const std::filesystem::path& dir) {
  if (!o.record_path.empty()) return o.record_path;
  if (s.output.record.empty()) return {};
  const std::filesystem::path p(s.output.record);
  return (p.is_absolute() ? p : dir / p).string();
}

// summary.json's "security": the mode, the lasting keystore, and the participants that
// DDS-Security refused during the run (with the nodes that refused them).
nlohmann::ordered_json security_json(const LaunchSecurity& sec, const std::map<std::string, Refused>& refused) {
  nlohmann::ordered_json j;
  j["mode"] = scenario::to_string(sec.mode());
  if (sec.mode() == scenario::SecurityMode::Off)
    j["warning"] = "no authentication, access control or encryption: any process reaching the domain could read and "
                   "steer this run";
  if (sec.mode() == scenario::SecurityMode::Keystore) j["keystore"] = sec.keystore().string();
  nlohmann::ordered_json r = nlohmann::ordered_json::array();
  for (const auto& [guid, x] : refused) r.push_back({{"guid_prefix", guid}, {"reason", x.reason}, {"refused_by", x.by}});
  j["refused_participants"] = r;
  return j;
}

std::string refused_line(const std::map<std::string, Refused>& refused) {
  std::string lines;
  for (const auto& [guid, x] : refused) lines += "  intruder   participant " + guid + " refused by DDS-Security: " + x.reason + "\n";
  return lines;
}

// A folder only this user can read, removed with everything in it when the launch ends: the
// node processes' reports of foreign participants.
class PrivateDir {
 public:
  PrivateDir() {
    char tmpl[] = "/tmp/gnc-launch-XXXXXX";
    if (::mkdtemp(tmpl) == nullptr) throw std::runtime_error(std::string("cannot create a private folder in /tmp: ") +
                                                             std::strerror(errno));
    path_ = tmpl;
  }
  ~PrivateDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  PrivateDir(const PrivateDir&) = delete;
  PrivateDir& operator=(const PrivateDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// lost: samples the recorder could not take in time (it never slows the run instead).
std::string recording_line(const std::string& path, const recorder::TopicCounts& c, std::uint64_t lost = 0) {
  std::uint64_t total = 0;
  for (std::uint64_t n : c) total += n;
  return "  recording  " + path + "   " + std::to_string(total) + " messages (" +
         recorder::counts_text(c, recorder::select_topics({}, "")) + ")" +
         (lost ? ", " + std::to_string(lost) + " LOST" : "") + "\n";
}

// The launch's domain: transport.domain_id, or a free one of the lease range (auto); held alone
// for the whole launch either way.
dds::DomainLease lease_domain(const scenario::Scenario& s) {
  return s.transport.domain_id ? dds::DomainLease::acquire_fixed(static_cast<int>(*s.transport.domain_id))
                               : dds::DomainLease::acquire();
}

// What a process of the user's own needs to join the launch in an external role (docs/topics.md,
// "Writing your own node"), on `out` before any node starts: the domain, the launch id and the
// user_data that claims the role, and with DDS-Security the files of the role's identity.
void print_external(const scenario::Scenario& s, int domain, const std::string& launch_id, const LaunchSecurity& sec,
                    std::ostream& out) {
  for (scenario::ExternalRole role : s.guidance.external) {
    const char* name = scenario::to_string(role);
    char timeout[32];
    std::snprintf(timeout, sizeof timeout, "%g", s.transport.timeout_s);
    out << "  external   " << name << ": domain " << domain << ", launch id " << launch_id
        << "; start your node now, the run waits up to " << timeout << " s (transport.timeout_s) for it to report Ready\n"
        << "    user_data    " << dds::external_user_data(launch_id, {role_node(role)}) << "\n";
    const std::optional<dds::SecurityFiles> f = sec.identity(name);
    if (!f) {
      out << "    security     off: no identity needed\n";
      continue;
    }
    out << "    identity     " << f->identity << " (DDS-Security: PKI-DH, Access-Permissions, AES-GCM-GMAC)\n"
        << "    ca           " << f->ca << "\n"
        << "    certificate  " << f->certificate << "\n"
        << "    private_key  " << f->private_key << "\n"
        << "    governance   " << f->governance << "\n"
        << "    permissions  " << f->permissions << "\n";
  }
  out.flush();
}

// summary.json's entry for an external role: the participant admitted to it (as the nodes saw it).
nlohmann::ordered_json external_node(const std::string& role, const nlohmann::ordered_json& external) {
  nlohmann::ordered_json n = {{"name", role}, {"external", true}};
  for (const auto& p : external)
    if (p["identity"].get<std::string>() == "external " + role) {
      n["participant"] = p["name"];
      n["guid"] = p["guid"];
      n["admitted_by"] = p["admitted_by"];
    }
  return n;
}

std::string external_lines(const scenario::Scenario& s, const nlohmann::ordered_json& external) {
  std::string lines;
  for (scenario::ExternalRole r : s.guidance.external) {
    const nlohmann::ordered_json n = external_node(scenario::to_string(r), external);
    lines += std::string("  external   ") + scenario::to_string(r) + ": participant " +
             (n.contains("participant") ? "\"" + n["participant"].get<std::string>() + "\" " + n["guid"].get<std::string>()
                                        : std::string("none admitted")) +
             "\n";
  }
  return lines;
}

int launch_distributed(const LaunchOptions& o, const scenario::Scenario& s, const dds::DomainLease& lease,
                       const std::filesystem::path& dir, std::ostream& out, std::ostream& err) {
  const int domain = lease.domain_id();
  const bool picked = !s.transport.domain_id;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string record = record_file(o, s, dir);
  // The keystore (ephemeral: made now, removed when `sec` goes, whatever ends the run).
  std::unique_ptr<LaunchSecurity> security;
  try {
    security = std::make_unique<LaunchSecurity>(s, domain, !record.empty(), err);
  } catch (const std::invalid_argument& e) {
    err << o.scenario_path << ": transport.security: " << e.what() << "\n";
    return 2;
  }
  const LaunchSecurity& sec = *security;
  // What earlier launches left in shared memory: a launch killed whole (launcher and nodes)
  // removes nothing itself (docs/topics.md, "Stale shared memory").
  const dds::ShmCleanReport left = dds::clean_stale_shm();
  if (left.files_removed > 0)
    err << "removed " << left.files_removed << " shared-memory files that earlier runs left (" << left.ports_removed
        << " ports, " << left.segments_removed << " segments; no live process held them)\n";
  if (left.unknown > 0)
    err << "left " << left.unknown << " shared-memory ports or segments without lock files in place: the memory maps of "
        << "some processes cannot be read, so whether they are held is unknown\n";
  const std::vector<msg::NodeId> ids = started_processes(s);  // the bridge may play two roles; no external one
  // Stale outputs must not pass for this run's (the folder is gnc's: claim_output_dir).
  std::filesystem::remove(dir / "summary.json");
  std::filesystem::remove(dir / "trajectory.csv");
  std::filesystem::remove(dir / bridge::kLinkStatsFile);
  collect_refused(dir);
  std::map<msg::NodeId, std::string> executables;
  if (leon2_target(s)) executables[msg::NodeId::DragTracking] = "gnc-bridge";
  // The recorder's readers exist before any node starts, and the nodes (--recording) wait for
  // them before they report Ready: every sample of the run reaches the file.
  std::optional<recorder::Recorder> rec;
  // The launch's identity: its key goes to the node processes only (their environment).
  const dds::LaunchKey key = dds::LaunchKey::generate();
  const PrivateDir reports;
  std::vector<std::string> args = {"--scenario", std::filesystem::absolute(o.scenario_path).string(), "--domain",
                                   std::to_string(domain), "--out", std::filesystem::absolute(dir).string(),
                                   "--report-dir", reports.path()};
  if (scenario::uses_catalog(s.guidance.trajectory_update))
    args.insert(args.end(), {"--catalog", s.guidance.trajectory_update.catalog});
  for (const std::string& a : sec.node_args()) args.push_back(a);
  for (scenario::ExternalRole r : s.guidance.external) args.insert(args.end(), {"--external", scenario::to_string(r)});
  if (!record.empty()) {
    recorder::RecorderOptions ro;
    ro.dds.domain_id = domain;
    ro.dds.interfaces = s.transport.interfaces;
    ro.dds.peers = s.transport.peers;
    ro.dds.timeout_s = s.transport.timeout_s;
    ro.dds.security = sec.recorder();
    ro.dds.launch = launch_membership(key, "recorder", {}, s);  // the nodes count its readers
    ro.topics = recorder::select_topics({}, "");
    ro.out_path = record;
    ro.metadata = {recorder::scenario_metadata(scenario::dump_scenario(s))};  // for gnc replay --drive
    rec.emplace(ro);
    rec->start();
    args.push_back("--recording");
  }
  // With a recorder alive, the supervisor may not remove the domain's port files: done below.
  SuperviseOptions so;
  so.domain_id = domain;
  so.exclusive_domain = picked && !rec;
  so.timeout_s = s.transport.timeout_s;
  so.env = {std::string(dds::kLaunchKeyEnv) + "=" + key.hex()};
  so.executables = executables;
  print_external(s, domain, key.id(), sec, out);
  const SupervisedRun run = supervise(ids, o.bin_dir.empty() ? default_bin_dir() : o.bin_dir, args, so, err);
  std::string recorded;
  if (rec) {
    const recorder::TopicCounts counts = rec->stop();
    recorded = recording_line(record, counts, rec->progress().lost);
    rec.reset();
    if (picked) dds::remove_domain_ports(domain);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (const ChildReport& c : run.children)
    nodes.push_back({{"name", msg::node_name(c.node)}, {"pid", c.pid}, {"status", c.status_text()}});
  const nlohmann::ordered_json external = detail::merge_external_reports(reports.path());
  for (scenario::ExternalRole r : s.guidance.external) nodes.push_back(external_node(scenario::to_string(r), external));
  const std::string link_json =
      std::filesystem::exists(dir / bridge::kLinkStatsFile) ? read_text(dir / bridge::kLinkStatsFile) : std::string();
  const auto refused = collect_refused(dir);
  const nlohmann::ordered_json foreign = detail::merge_peer_reports(reports.path());
  if (!run.completed || !std::filesystem::exists(dir / "summary.json")) {
    err << "run failed (dds, domain " << domain << "): "
        << (run.message.empty() ? "the environment wrote no summary" : run.message) << "\n"
        << external_lines(s, external) << detail::foreign_lines(foreign, domain) << recorded << refused_line(refused);
    if (!link_json.empty()) err << "  leon2 link " << (dir / bridge::kLinkStatsFile).string() << ": " << link_json;
    return 1;
  }
  const std::string summary =
      full_summary(read_text(dir / "summary.json"), "dds", nodes, foreign, link_json, security_json(sec, refused));
  write_text(dir / "summary.json", summary);
  write_text(dir / "scenario.yaml", scenario::dump_scenario(s));
  const nodes::RunSummary r = nodes::parse_summary_json(summary);
  out << result_table(s, r, "dds, domain " + std::to_string(domain)) << external_lines(s, external)
      << detail::foreign_lines(foreign, domain);
  out << "  security   " << sec.describe() << "\n" << refused_line(refused);
  out << "  outputs    " << (dir / "summary.json").string() << ", " << (dir / "trajectory.csv").string() << "   wall "
      << wall_s << " s\n" << recorded;
  return r.result.status == msg::RunStatus::Completed ? 0 : 1;
}

// An external role needs the nodes as processes, and not the LEON2 guest (which plays the
// guidance roles); std::invalid_argument otherwise (bad input).
void check_external(const LaunchOptions& o, const scenario::Scenario& s) {
  if (s.guidance.external.empty()) return;
  const std::string what = o.external.empty() ? "guidance.external" : "--external";
  if (o.in_process)
    throw std::invalid_argument(o.scenario_path + ": " + what + ": a process of your own joins a distributed launch only; "
                                "--in-process runs every node in this process");
  if (leon2_target(s))
    throw std::invalid_argument(o.scenario_path + ": " + what + ": cannot be combined with guidance.target leon2-qemu: the "
                                "LEON2 guest plays the guidance roles");
}

// The scenario's catalog file: as named, or `auto` resolved by o.resolve_catalog.
std::string catalog_file(const LaunchOptions& o, const scenario::Scenario& s, const scenario::KeyPlaces& places) {
  const std::string& named = s.guidance.trajectory_update.catalog;
  if (named != "auto") return named;
  if (!o.resolve_catalog)
    throw nodes::catalog_error(places, "auto needs the catalog prepared before the nodes start (gnc launch does; or gnc "
                                       "prepare SCENARIO --out FILE and name the file)");
  try {
    return o.resolve_catalog(s);
  } catch (const std::runtime_error& e) {
    throw nodes::catalog_error(places, e.what());
  }
}

}  // namespace

int launch(const LaunchOptions& o, std::ostream& out, std::ostream& err) {
  scenario::Scenario s;
  scenario::KeyPlaces places;
  try {
    s = nodes::load_run_scenario(o.scenario_path, &places);
    for (const std::string& role : o.external) {
      try {
        scenario::add_external_role(s, role);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(o.scenario_path + ": --external " + role + ": " + e.what());
      }
    }
    check_external(o, s);
    if (scenario::uses_catalog(s.guidance.trajectory_update)) {
      s.guidance.trajectory_update.catalog = catalog_file(o, s, places);
      nodes::check_catalog(s, places);  // once, here: the node processes read the checked file
    }
  } catch (const scenario::ScenarioError& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << e.what() << "\n";
    return 2;
  }
  if (leon2_target(s)) {
    try {
      bridge::check_bridge_prerequisites();
    } catch (const std::exception& e) {
      err << o.scenario_path << ": guidance.target leon2-qemu: " << e.what() << "\n";
      return 2;
    }
  }
  // Refused before anything is created or started: a domain another launch holds.
  std::optional<dds::DomainLease> lease;
  if (!o.in_process) {
    try {
      lease.emplace(lease_domain(s));
    } catch (const dds::DomainLeaseRefused& e) {
      err << o.scenario_path << ": transport.domain_id: " << e.what() << "\n";
      return 2;
    } catch (const std::runtime_error& e) {
      err << "run failed: " << e.what() << "\n";
      return 1;
    }
  }
  const std::filesystem::path dir = o.out_dir.empty() ? std::filesystem::path(s.output.dir) : std::filesystem::path(o.out_dir);
  try {
    claim_output_dir(dir);  // new, empty, or written by gnc before: nothing else is replaced
  } catch (const OutputRefused& e) {
    const std::string what = dir.string() + ": " + e.what();
    if (!o.out_dir.empty()) err << "--out " << what << "\n";
    else err << places.error("output.dir", what).what() << "\n";
    return 2;
  }
  if (const std::string record = record_file(o, s, dir); !record.empty()) {
    try {
      check_output_file(record);
    } catch (const OutputRefused& e) {
      const std::string what = record + ": " + e.what();
      if (!o.record_path.empty()) err << "--record " << what << "\n";
      else err << places.error("output.record", what).what() << "\n";
      return 2;
    }
  }
  try {
    if (o.in_process) {
      const std::string record = record_file(o, s, dir);
      std::optional<recorder::McapSink> sink;
      if (!record.empty()) {
        sink.emplace();
        sink->open(record, recorder::select_topics({}, ""), mcap::Compression::Zstd);
        sink->add_metadata(recorder::scenario_metadata(scenario::dump_scenario(s)));  // for gnc replay --drive
      }
      const InProcessRun r = run_in_process(s, sink ? &*sink : nullptr);
      if (sink) sink->close();
      write_text(dir / "scenario.yaml", scenario::dump_scenario(s));
      write_text(dir / "trajectory.csv", r.trajectory_csv);
      nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
      for (const char* n : {"environment", "navigation", "trajectory_update", "drag_tracking"})
        nodes.push_back({{"name", n}, {"pid", static_cast<int>(::getpid())}});
      write_text(dir / "summary.json",
                 full_summary(r.summary_json, "in-process", nodes, nlohmann::ordered_json::array(), r.leon2_link_json));
      out << result_table(s, r.summary, "in-process");
      out << "  outputs    " << (dir / "summary.json").string() << ", " << (dir / "trajectory.csv").string()
          << "   wall " << r.summary.wall_s << " s\n";
      if (sink) out << recording_line(record, sink->counts());
      return r.summary.result.status == msg::RunStatus::Completed ? 0 : 1;
    }
    return launch_distributed(o, s, *lease, dir, out, err);
  } catch (const std::exception& e) {
    err << "run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gnc::launch
