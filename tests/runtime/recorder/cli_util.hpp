// Helpers of the end-to-end recorder tests: the gnc binary, child processes, temp folders,
// per-topic counts of an MCAP file by gnc::mcap::Reader and by @mcap/core (read_mcap.mjs).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace gnc_test {

std::string gnc_bin();
std::string scenario(const std::string& name);
std::string fresh_dir(const std::string& name);  // removed and re-created
std::string slurp(const std::string& path);
// Writes the shipped scenario `name` into dir with its first `from` replaced by `to`; returns
// the path written, or "" when `from` is not in it.
std::string scenario_with(const std::string& name, const std::string& dir, const std::string& from,
                          const std::string& to);

struct Command {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
Command run(const std::vector<std::string>& argv);  // waits for the end

// Starts argv with stdout and stderr sent to files; returns the pid.
int spawn(const std::vector<std::string>& argv, const std::string& out_file, const std::string& err_file);
// Waits up to timeout_s for pid; returns its exit code, -1 on a signal, -2 on timeout (then
// the child is killed).
int wait_exit(int pid, double timeout_s);

using Counts = std::map<std::string, long>;
// gnc::mcap::Reader: verify(), then count messages by channel topic; also checks that the
// sequence numbers of every channel are 1, 2, 3 ...
Counts read_counts_cpp(const std::string& file);
// node read_mcap.mjs FILE: the indexed and the stream counts must agree; returns them.
Counts read_counts_js(const std::string& file);

}  // namespace gnc_test
