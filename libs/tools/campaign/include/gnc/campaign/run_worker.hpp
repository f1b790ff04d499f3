// The campaign's runs fly in worker processes (`gnc mc worker`), so that a run costs one case at
// worst, never the campaign: a worker that dies (a signal, an exit) or gives no result within
// the run's wall-clock limit is ended with its process group (the node processes of a dds
// launch included), the run is recorded as failed with the reason, and the next run gets a
// fresh worker. A worker flies one run at a time; it dies with the thread that started it.
//
// Protocol over a Unix socket pair (the worker's stdin and stdout; the run's own output on
// stdout goes to stderr): the worker sends the frame "ready" once started; then, per run, the
// campaign sends a frame with the case's scenario YAML and the worker answers three frames: "ok"
// or the error, the run's summary.json, its trajectory.csv. A frame is its length in decimal, a
// newline, and the bytes. A run's wall-clock limit counts from its request, not from the
// worker's start-up.
#pragma once

#include <functional>
#include <string>
#include <sys/types.h>

namespace gnc::campaign {

struct WorkerSetup {
  std::string executable;     // the gnc program
  bool dds = false;           // runs through gnc launch (the node processes over Fast DDS)
  std::string bin_dir;        // dds: where the node executables are (empty: beside gnc)
};

struct WorkerResult {
  std::string failure;        // empty: the run has a result (which may itself be a failed run)
  std::string summary_json;
  std::string trajectory_csv;
};

class RunWorker {
 public:
  explicit RunWorker(WorkerSetup setup) : setup_(std::move(setup)) {}
  ~RunWorker();  // ends the worker: EOF on its input, SIGKILL to its group after a grace period
  RunWorker(const RunWorker&) = delete;
  RunWorker& operator=(const RunWorker&) = delete;

  // Flies the scenario; timeout_s <= 0: no limit. started(pid) is called once the request is
  // sent (a test hook). Never throws for a failure of the worker: that is WorkerResult::failure.
  WorkerResult fly(const std::string& scenario_yaml, double timeout_s, const std::function<void(pid_t)>& started = {});

  // Ends the worker, if one runs (also done by the destructor).
  void finish();

  // The largest resident set of this object's workers that have ended so far [kB].
  long peak_rss_kb() const { return peak_rss_kb_; }

 private:
  void start();
  // Ends the worker now (SIGKILL to its process group); returns how it ended ("killed by signal 9").
  std::string stop(bool kill_now);

  WorkerSetup setup_;
  pid_t pid_ = -1;
  int fd_ = -1;
  long peak_rss_kb_ = 0;
};

// The worker's side (`gnc mc worker [--transport dds] [--bin-dir DIR]`): serves requests on
// stdin until EOF; returns the exit code.
int worker_main(bool dds, const std::string& bin_dir);

}  // namespace gnc::campaign
