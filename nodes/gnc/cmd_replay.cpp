// gnc replay FILE.mcap [--rate R] [--topics T...] [--start-offset S] [--loop] [--lockstep]
//                      [--domain D] [--wait-subscribers N] [--keystore DIR [--identity NAME]]
//   republishes the recording over DDS (timed, or tick by tick with --lockstep). --keystore
//   joins a secured run: as identity NAME (default replay), or in lockstep with live nodes
//   each stand-in as the node it plays; it publishes only what the permissions allow.
//   Exit codes: 0 done, 1 DDS error or live nodes that stopped answering, 2 bad usage or a
//   recording refused at the door (not a regular file, too large, truncated or corrupt).
// gnc replay FILE.mcap --drive NODE --compare [--scenario S.yaml] [--set key=value ...]
//                      [--transport in-process|dds]
//   feeds a fresh NODE its recorded inputs and compares its outputs with the recorded ones.
//   Exit codes: 0 identical, 1 different, 2 bad usage, bad scenario or unreadable recording,
//   3 the node failed, died or stalled.
// docs/recording.md.
#include <CLI/CLI.hpp>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/launch_security.hpp"
#include "gnc/mcap/error.hpp"
#include "gnc/recorder/topic_selection.hpp"
#include "gnc/replay/drive.hpp"
#include "gnc/replay/publish.hpp"
#include "gnc/replay/scenario_source.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop = true; }

struct ReplayArgs {
  std::string file;
  double rate = 1.0;
  std::vector<std::string> topics;
  double start_offset_s = 0.0;
  bool loop = false;
  bool lockstep = false;
  int domain = -1;
  int wait_subscribers = 0;
  double timeout_s = 30.0;
  std::string drive;
  bool compare = false;
  std::string scenario;
  std::vector<std::string> sets;
  std::string transport = "in-process";
  std::string bin_dir;
  std::string keystore;
  std::string identity = gnc::launch::kReplayIdentity;
};

std::string self_dir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

// A private folder for the driven node's scenario, outputs and log; removed at the end.
struct WorkDir {
  WorkDir() {
    std::string t = (std::filesystem::temp_directory_path() / "gnc_replay_XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary folder");
    path = t;
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string path;
};

// --drive --compare: 0 identical, 1 different, 2 bad input, 3 the driven node failed.
constexpr int kDrivenNodeFailed = 3;

int run_drive(const ReplayArgs& a) {
  const gnc::msg::NodeId node = gnc::cli::input([&] {
    const gnc::msg::NodeId n = gnc::replay::drivable_node(a.drive);
    if (!a.compare) throw std::invalid_argument("--drive needs --compare");
    return n;
  });
  const gnc::replay::Recording rec = gnc::cli::input([&] { return gnc::replay::load_recording(a.file); });
  WorkDir work;
  const gnc::replay::PreparedScenario p = gnc::cli::input([&] {
    return gnc::replay::prepare_scenario(a.scenario, rec.scenario_yaml ? &*rec.scenario_yaml : nullptr, a.sets, work.path);
  });
  gnc::replay::DriveOptions o;
  o.node = node;
  o.transport = a.transport == "dds" ? gnc::replay::Transport::Dds : gnc::replay::Transport::InProcess;
  o.scenario_path = p.path;
  o.bin_dir = a.bin_dir.empty() ? self_dir() : a.bin_dir;
  o.work_dir = work.path;
  const gnc::replay::DriveResult r = gnc::replay::drive(rec, p.scenario, o);
  std::cout << "drive      " << gnc::msg::node_name(node) << " (" << a.transport << "), " << r.inputs
            << " recorded inputs over " << r.ticks << " ticks from " << a.file << '\n'
            << gnc::replay::comparison_text(r.comparison);
  if (!r.failure.empty()) {
    std::cerr << "gnc replay: the driven node failed: " << r.failure << '\n';
    return kDrivenNodeFailed;
  }
  return r.comparison.identical() ? gnc::cli::kSuccess : gnc::cli::kRunFailed;
}

int run_publish(const ReplayArgs& a) {
  gnc::replay::PublishOptions o;
  std::optional<gnc::dds::DomainLease> lease;
  gnc::cli::input([&] {
    if (!a.topics.empty()) o.topics = gnc::recorder::select_topics(a.topics, "");
    o.rate = a.rate;
    o.start_offset_s = a.start_offset_s;
    o.loop = a.loop;
    o.lockstep = a.lockstep;
    o.wait_subscribers = a.wait_subscribers;
    o.dds.timeout_s = a.timeout_s;
    if (a.domain >= 0) {
      o.dds.domain_id = a.domain;
      gnc::dds::validate(o.dds);
    }
  });
  // A recording refused at the door (not a regular file, too large, truncated or corrupt) is bad input.
  const gnc::replay::Recording rec = gnc::cli::input(
      [&] { return gnc::replay::load_recording(a.file, a.lockstep ? std::vector<gnc::msg::Topic>{} : o.topics); });
  if (a.domain < 0) {
    lease.emplace(gnc::dds::DomainLease::acquire());
    o.dds.domain_id = lease->domain_id();
  }
  if (!a.keystore.empty()) {
    // What this replay will write must be permitted: a clear refusal now, not a DDS error later.
    gnc::security::Grant needed{a.identity, {}, {}};
    for (const auto& m : rec.messages)
      if (o.topics.empty() || std::find(o.topics.begin(), o.topics.end(), m.topic) != o.topics.end())
        if (std::find(needed.publish.begin(), needed.publish.end(), gnc::msg::topic_name(m.topic)) == needed.publish.end())
          needed.publish.push_back(gnc::msg::topic_name(m.topic));
    if (!a.lockstep) gnc::launch::check_grant(gnc::security::read_keystore(a.keystore), a.keystore, needed, o.dds.domain_id);
    o.dds.security = gnc::security::identity_files(a.keystore, a.identity);
    if (a.lockstep) o.keystore = a.keystore;
  }
  g_stop = false;
  o.stop = &g_stop;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  std::cerr << "gnc replay: " << rec.messages.size() << " samples of " << a.file << " on domain " << o.dds.domain_id
            << (a.lockstep ? " in lockstep" : "") << '\n';
  const gnc::replay::PublishReport r = gnc::replay::publish_recording(rec, o);
  if (lease) gnc::dds::remove_domain_ports(lease->domain_id());
  std::cout << "published " << r.published << " samples on domain " << o.dds.domain_id << " in " << r.wall_s << " s";
  if (a.lockstep) {
    std::cout << ", " << r.ticks << " ticks";
    if (!r.live.empty()) {
      std::cout << ", live:";
      for (gnc::msg::NodeId n : r.live) std::cout << ' ' << gnc::msg::node_name(n);
      std::cout << " (" << r.live_outputs << " samples from them)";
    }
  } else {
    std::cout << ", " << r.passes << " passes";
  }
  std::cout << (r.stopped ? " (stopped by signal)" : "") << '\n';
  return gnc::cli::kSuccess;
}

gnc::cli::Registrar reg{"replay", [](CLI::App& app, int& rc) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* c = app.add_subcommand("replay", "Republish a recording over DDS, or drive one node with it and compare");
  c->add_option("file", a->file, "MCAP recording")->required();
  c->add_option("--rate", a->rate, "Speed factor of the recorded timing (0: as fast as possible; default 1)");
  c->add_option("--topics", a->topics, "Topics to replay, e.g. gnc/tick (default: all)");
  c->add_option("--start-offset", a->start_offset_s, "Skip this many seconds of the recording's start");
  c->add_flag("--loop", a->loop, "Repeat until SIGINT/SIGTERM");
  c->add_flag("--lockstep", a->lockstep, "Follow the recorded ticks; the nodes of unselected topics are live");
  c->add_option("--domain", a->domain, "DDS domain id (default: a leased one, 100..199)");
  c->add_option("--wait-subscribers", a->wait_subscribers, "Wait for this many readers on every topic first");
  c->add_option("--timeout", a->timeout_s, "Longest wait for DDS matching and live nodes, s (default 30)");
  c->add_option("--drive", a->drive, "Node to drive: navigation, trajectory-update, drag-tracking");
  c->add_flag("--compare", a->compare, "Compare the driven node's outputs with the recorded ones");
  c->add_option("--scenario", a->scenario, "Scenario for the driven node (default: the one in the recording)");
  c->add_option("--set", a->sets, "Scenario override key.path=value, e.g. guidance.tracking.parameters.damping=0.8");
  c->add_option("--transport", a->transport, "Driven node in-process (default) or as a process over dds")
      ->check(CLI::IsMember({"in-process", "dds"}));
  c->add_option("--bin-dir", a->bin_dir, "Folder of the node executables (default: beside gnc)");
  c->add_option("--keystore", a->keystore, "Join a secured run with identities of this keystore (gnc security init)");
  c->add_option("--identity", a->identity, "The keystore identity to publish as (default replay)");
  c->callback([a, &rc] {
    rc = a->drive.empty() ? gnc::cli::run_verb("gnc replay", [&] { return run_publish(*a); })
                          : gnc::cli::run_verb("gnc replay", [&] { return run_drive(*a); }, std::cerr, kDrivenNodeFailed);
  });
}};

}  // namespace
