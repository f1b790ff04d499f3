#include "cli_util.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "gnc/mcap/reader.hpp"

namespace fs = std::filesystem;

namespace gnc_test {

std::string gnc_bin() { return std::string(GNC_BIN_DIR) + "/gnc"; }
std::string scenario(const std::string& name) { return std::string(GNC_SOURCE_DIR) + "/scenarios/" + name; }

std::string scenario_with(const std::string& name, const std::string& dir, const std::string& from,
                          const std::string& to) {
  std::string yaml = slurp(scenario(name));
  const auto at = yaml.find(from);
  if (at == std::string::npos) return "";
  yaml.replace(at, from.size(), to);
  const std::string file = dir + "/" + name;
  std::ofstream(file) << yaml;
  return file;
}

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gnc_recorder_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

int spawn(const std::vector<std::string>& argv, const std::string& out_file, const std::string& err_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(int pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int st = 0;
  while (::waitpid(pid, &st, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      return -2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

Command run(const std::vector<std::string>& argv) {
  const std::string base = fs::temp_directory_path() / ("gnc_recorder_test_" + std::to_string(::getpid()));
  Command c;
  c.code = wait_exit(spawn(argv, base + ".out", base + ".err"), 280.0);
  c.out = slurp(base + ".out");
  c.err = slurp(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return c;
}

Counts read_counts_cpp(const std::string& file) {
  gnc::mcap::Reader r(file);
  r.verify();
  Counts counts;
  for (const auto& [id, ch] : r.channels()) counts[ch.topic] = 0;
  gnc::mcap::MessageStream s = r.messages();
  gnc::mcap::Message m;
  std::map<uint16_t, std::vector<uint32_t>> seqs;
  while (s.next(m)) {
    ++counts[r.channels().at(m.channel_id).topic];
    seqs[m.channel_id].push_back(m.sequence);
  }
  for (auto& [id, v] : seqs) {
    std::sort(v.begin(), v.end());
    for (size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], i + 1) << r.channels().at(id).topic;
  }
  return counts;
}

Counts read_counts_js(const std::string& file) {
  const std::string cmd = "node '" GNC_MCAP_JS_DIR "/read_mcap.mjs' '" + file + "' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed");
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int st = ::pclose(p);
  if (st != 0) throw std::runtime_error("read_mcap.mjs failed: " + out);
  const nlohmann::json j = nlohmann::json::parse(out);
  Counts indexed = j.at("indexed").at("counts").get<Counts>();
  const Counts stream = j.at("stream").at("counts").get<Counts>();
  EXPECT_EQ(indexed, stream);
  EXPECT_TRUE(j.at("indexed").at("ordered").get<bool>());
  for (const auto& [topic, ch] : j.at("indexed").at("channels").items()) {
    EXPECT_EQ(ch.at("messageEncoding"), "cdr") << topic;
    EXPECT_EQ(ch.at("schemaEncoding"), "omgidl") << topic;
    if (!indexed.count(topic)) indexed[topic] = 0;
  }
  return indexed;
}

}  // namespace gnc_test
