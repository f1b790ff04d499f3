#include "gnc/launch/node_process.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/launch/heartbeat.hpp"
#include "gnc/launch/launch_security.hpp"
#include "gnc/launch/process_roles.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/scenario/scenario_error.hpp"
#include "peer_report.hpp"

namespace gnc::launch {

namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// A node told to stop ends within kStopTeardown_s. Its teardown after the stop (the node's and
// the DDS participant's destructors) once kept an orphaned node alive for over a minute after
// SIGTERM, in a CI run of RecordCrash.SigkillOfTheRecordingLauncherLosesAtMostTheLastSecond
// (all four nodes had printed their stop; not reproduced in 20 runs under load): past the limit SIGALRM ends
// the process, naming it on stderr. Stale shared-memory files are the launcher's clean-up.
constexpr unsigned kStopTeardown_s = 10;
char g_teardown_message[200];
std::size_t g_teardown_length = 0;
extern "C" void on_teardown_alarm(int) {
  if (::write(STDERR_FILENO, g_teardown_message, g_teardown_length) < 0) {
  }
  ::_exit(1);
}
void bound_the_teardown(const std::string& prefix) {
  std::snprintf(g_teardown_message, sizeof g_teardown_message,
                "%steardown did not end within %u s of the stop signal: exiting\n", prefix.c_str(), kStopTeardown_s);
  g_teardown_length = std::strlen(g_teardown_message);
  struct sigaction sa {};
  sa.sa_handler = on_teardown_alarm;
  ::sigaction(SIGALRM, &sa, nullptr);
  ::alarm(kStopTeardown_s);
}

// GNC_FAULT=<kill|stop>:<node name>@<N>: the signal to raise after N dispatched messages.
struct Fault {
  long after = -1;
  int signal = 0;
};

Fault fault_for(msg::NodeId id) {
  const char* f = std::getenv("GNC_FAULT");
  if (!f) return {};
  const std::string s(f);
  const auto colon = s.find(':'), at = s.find('@');
  if (colon == std::string::npos || at == std::string::npos || at < colon) return {};
  if (s.substr(colon + 1, at - colon - 1) != msg::node_name(id)) return {};
  const std::string kind = s.substr(0, colon);
  return {std::atol(s.c_str() + at + 1), kind == "kill" ? SIGKILL : kind == "stop" ? SIGSTOP : 0};
}

dds::DdsConfig dds_config(const scenario::Scenario& s, int domain, std::optional<dds::SecurityFiles> security) {
  dds::DdsConfig c;
  c.domain_id = domain;
  c.interfaces = s.transport.interfaces;
  c.peers = s.transport.peers;
  c.timeout_s = s.transport.timeout_s;
  c.security = std::move(security);
  return c;
}

// At the end of the process (any return path), the participants the bus refused go to the
// launcher (launch_security.hpp).
struct RefusedReport {
  const dds::DdsBus& bus;
  msg::NodeId id;
  std::string out_dir;
  ~RefusedReport() {
    try {
      write_refused(out_dir, id, bus.refused_participants());
    } catch (...) {
    }
  }
};

}  // namespace

int node_process_main(msg::NodeId id, int argc, char** argv, NodeMaker make, NodeFinish finish) {
  const std::string name = msg::node_name(id);
  CLI::App app{"gnc " + name + " node (started by gnc launch)"};
  std::string scenario_path, out_dir = ".", keystore;
  int domain = -1;
  bool recording = false;
  int heartbeat_fd = -1;
  std::string catalog;
  std::string report_dir;
  std::vector<std::string> external;
  app.add_option("--scenario", scenario_path, "Scenario YAML")->required();
  app.add_option("--external", external, "A role a process of the user's own plays (gnc launch --external)");
  app.add_option("--catalog", catalog, "The prepared sensitivity catalog (the launcher's file for the scenario's auto)");
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--out", out_dir, "Output folder");
  app.add_flag("--recording", recording, "A recorder takes part: wait for its readers too");
  app.add_option(kHeartbeatFdOption, heartbeat_fd, "Socket to send heartbeats to the supervisor on");
  app.add_option("--keystore", keystore, "DDS-Security keystore folder (the launch's; transport.security)");
  app.add_option("--report-dir", report_dir, "Folder to write the participants not of this launch to, at exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  scenario::Scenario s;
  dds::DdsConfig cfg;
  try {
    s = nodes::load_run_scenario(scenario_path);
    for (const std::string& role : external) scenario::add_external_role(s, role);
    cfg = dds_config(s, domain, process_security(id, s, keystore));
    if (const std::optional<dds::LaunchKey> key = dds::LaunchKey::from_environment())
      cfg.launch = launch_membership(*key, name, process_roles(id, s), s);
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  }
  if (!catalog.empty()) s.guidance.trajectory_update.catalog = catalog;
  const std::string prefix = name + ": ";
  if (!cfg.launch)
    std::cerr << prefix << "no launch identity (" << dds::kLaunchKeyEnv << " unset): samples of every participant on domain "
              << domain << " are accepted\n";
  const HeartbeatSender heartbeat(heartbeat_fd, heartbeat_period_s(s.transport.timeout_s));
  try {
    dds::DdsBus bus(cfg, "gnc-" + name);
    const RefusedReport refused{bus, id, out_dir};
    // At every exit from here on: what the bus saw of participants not of this launch.
    const struct PeerReport {
      const dds::DdsBus& bus;
      const std::string& dir;
      const std::string& node;
      ~PeerReport() {
        if (!dir.empty()) detail::write_peer_report(dir, node, bus.foreign_participants(), bus.external_participants());
      }
    } report{bus, report_dir, name};
    std::unique_ptr<nodes::Node> node = make(s, bus, out_dir);
    const std::vector<nodes::EndpointNeed> needs = process_endpoint_needs(id, s, recording);
    for (const nodes::EndpointNeed& n : needs)
      if (n.writer) bus.advertise(n.topic);
    for (int i = 0; i < msg::kTopicCount; ++i)
      if (nodes::publishers(static_cast<msg::Topic>(i)).count(id)) bus.advertise(static_cast<msg::Topic>(i));
    const auto discovery_deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(s.transport.timeout_s);
    for (const nodes::EndpointNeed& n : needs) {
      auto matched = [&] { return n.writer ? bus.matched_readers(n.topic) : bus.matched_writers(n.topic); };
      while (matched() < n.remote && std::chrono::steady_clock::now() < discovery_deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (matched() < n.remote) {
        std::cerr << prefix << "discovery timed out: " << msg::topic_name(n.topic) << " "
                  << (n.writer ? "writer" : "reader") << " matched with fewer than " << n.remote
                  << " remote endpoints after " << s.transport.timeout_s << " s\n";
        return 3;
      }
    }
    node->start();
    const Fault fault = fault_for(id);
    long dispatched = 0;
    // SIGTERM/SIGINT end the node through the normal return path, so that the bus's
    // destructor removes its shared-memory files.
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    ::sigaction(SIGTERM, &sa, nullptr);
    ::sigaction(SIGINT, &sa, nullptr);
    auto last_input = std::chrono::steady_clock::now();
    while (!node->finished()) {
      if (!node->failure().empty()) {
        std::cerr << prefix << node->failure() << "\n";
        bus.publish(msg::NodeStatus{id, msg::NodeState::Failed, 0, 0, node->failure()});
        return 1;
      }
      if (g_stop_signal) {
        std::cerr << prefix << "stopped by " << ::strsignal(g_stop_signal) << " while waiting for " << node->waiting_for() << "\n";
        bound_the_teardown(prefix);
        return 1;
      }
      if (!bus.poll(0.1)) {
        if (std::chrono::steady_clock::now() - last_input < std::chrono::duration<double>(s.transport.timeout_s)) continue;
        std::ostringstream what_s;
        what_s << "no input for " << s.transport.timeout_s << " s, waiting for " << node->waiting_for();
        const std::string what = what_s.str();
        std::cerr << prefix << what << "\n";
        bus.publish(msg::NodeStatus{id, msg::NodeState::Failed, 0, 0, what});
        return 3;
      }
      last_input = std::chrono::steady_clock::now();
      if (++dispatched == fault.after && fault.signal) std::raise(fault.signal);
    }
    while (bus.poll(0.0)) {
    }
    if (finish) return finish(*node, out_dir);
    return node->failure().empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << prefix << e.what() << "\n";
    return 1;
  }
}

}  // namespace gnc::launch
