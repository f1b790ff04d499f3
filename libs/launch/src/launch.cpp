#include "gnc/launch/launch.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gnc/launch/in_process.hpp"
#include "gnc/launch/result_table.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::launch {

namespace {

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
}

// summary.json = the deterministic summary plus transport and node processes.
std::string full_summary(const std::string& core_json, const std::string& transport, const nlohmann::ordered_json& nodes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(core_json);
  nlohmann::ordered_json out;
  out["transport"] = transport;
  out["nodes"] = nodes;
  for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value();
  return out.dump(2) + "\n";
}

}  // namespace

int launch(const LaunchOptions& o, std::ostream& out, std::ostream& err) {
  scenario::Scenario s;
  try {
    s = scenario::load_scenario(o.scenario_path);
    nodes::make_tracker_config(s);
  } catch (const scenario::ScenarioError& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << o.scenario_path << ": " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path dir = o.out_dir.empty() ? std::filesystem::path(s.output.dir) : std::filesystem::path(o.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    err << dir.string() << ": cannot create output folder: " << ec.message() << "\n";
    return 2;
  }
  try {
    if (o.in_process) {
      const InProcessRun r = run_in_process(s);
      write_text(dir / "trajectory.csv", r.trajectory_csv);
      nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
      for (const char* n : {"environment", "navigation", "trajectory_update", "drag_tracking"})
        nodes.push_back({{"name", n}, {"pid", static_cast<int>(::getpid())}});
      write_text(dir / "summary.json", full_summary(r.summary_json, "in-process", nodes));
      out << result_table(s, r.summary, "in-process");
      out << "  outputs    " << (dir / "summary.json").string() << ", " << (dir / "trajectory.csv").string()
          << "   wall " << r.summary.wall_s << " s\n";
      return r.summary.result.status == msg::RunStatus::Completed ? 0 : 1;
    }
    err << "distributed launch: not built yet\n";
    return 1;
  } catch (const std::exception& e) {
    err << "run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace gnc::launch
