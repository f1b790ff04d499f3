// Independent Ipopt solves in parallel: Debian's Ipopt 3.11 has no mutex around MUMPS, which is
// not thread-safe (docs/entry_ocp.md, "Parallelism"), so they run in forked worker processes.
// Item k goes to worker k mod jobs; each worker writes its results to a temporary file of its
// own that the parent reads back, so the results (bytes) do not depend on the number of jobs.
// With jobs = 1 the items run in the calling process. Call it while the process has one thread.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gnc::ocp {

// work(k) for k in [0, n) in `jobs` worker processes; returns the results in item order.
// progress(done, n), if given, is called in the parent while it waits (when the count changed,
// at most every 0.2 s) and once at the end. Throws std::runtime_error naming a worker that failed
// (e.g. an exception in work) or an item without a result.
std::vector<std::string> run_in_workers(int n, int jobs, const std::function<std::string(int)>& work,
                                        const std::function<void(int done, int n)>& progress = {});

}  // namespace gnc::ocp
