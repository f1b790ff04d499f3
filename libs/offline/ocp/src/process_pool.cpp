#include "gnc/ocp/process_pool.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <thread>

namespace gnc::ocp {

namespace {

// A result record: item index, byte count, bytes.
bool write_record(std::FILE* f, int64_t k, const std::string& bytes) {
  const uint64_t n = bytes.size();
  return std::fwrite(&k, sizeof k, 1, f) == 1 && std::fwrite(&n, sizeof n, 1, f) == 1 &&
         (n == 0 || std::fwrite(bytes.data(), 1, n, f) == n);
}

bool read_record(std::FILE* f, int64_t& k, std::string& bytes) {
  uint64_t n = 0;
  if (std::fread(&k, sizeof k, 1, f) != 1 || std::fread(&n, sizeof n, 1, f) != 1) return false;
  bytes.resize(n);
  return n == 0 || std::fread(bytes.data(), 1, n, f) == n;
}

}  // namespace

std::vector<std::string> run_in_workers(int n, int jobs, const std::function<std::string(int)>& work,
                                        const std::function<void(int, int)>& progress) {
  std::vector<std::string> out(static_cast<size_t>(std::max(n, 0)));
  if (n <= 0) return out;
  jobs = std::max(1, std::min(jobs, n));
  if (jobs == 1) {
    for (int k = 0; k < n; ++k) {
      out[k] = work(k);
      if (progress) progress(k + 1, n);
    }
    return out;
  }
  auto* done = static_cast<std::atomic<int>*>(
      mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  if (done == MAP_FAILED) throw std::runtime_error("worker pool: mmap failed");
  new (done) std::atomic<int>(0);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  static std::atomic<unsigned> pool_counter{0};
  const std::string stem = "gnc_workers_" + std::to_string(getpid()) + "_" + std::to_string(pool_counter++) + "_";
  std::vector<std::filesystem::path> files;
  std::vector<pid_t> pids;
  for (int r = 0; r < jobs; ++r) {
    files.push_back(tmp / (stem + std::to_string(r) + ".bin"));
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("worker pool: fork failed");
    if (pid == 0) {
      std::FILE* f = std::fopen(files[r].c_str(), "wb");
      if (!f) _exit(3);
      try {
        for (int k = r; k < n; k += jobs) {
          if (!write_record(f, k, work(k))) _exit(4);
          std::fflush(f);
          done->fetch_add(1);
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "worker %d: %s\n", r, e.what());
        _exit(5);
      }
      _exit(std::fclose(f) == 0 ? 0 : 4);
    }
    pids.push_back(pid);
  }
  int last_shown = -1;
  std::vector<int> status(pids.size(), -1);
  for (;;) {
    const int d = done->load();
    if (progress && d != last_shown) progress(d, n), last_shown = d;
    bool alive = false;
    for (size_t r = 0; r < pids.size(); ++r) {
      if (status[r] != -1) continue;
      int st = 0;
      if (waitpid(pids[r], &st, WNOHANG) == pids[r]) status[r] = st;
      else alive = true;
    }
    if (!alive) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (progress && done->load() != last_shown) progress(done->load(), n);
  munmap(done, sizeof(std::atomic<int>));
  std::string failure;
  for (size_t r = 0; r < pids.size(); ++r)
    if (!WIFEXITED(status[r]) || WEXITSTATUS(status[r]) != 0)
      failure = "worker pool: worker " + std::to_string(r) + " failed";
  std::vector<char> got(static_cast<size_t>(n), 0);
  for (const auto& path : files) {
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      int64_t k = 0;
      std::string bytes;
      while (read_record(f, k, bytes))
        if (k >= 0 && k < n) out[k] = std::move(bytes), got[k] = 1;
      std::fclose(f);
    }
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  if (!failure.empty()) throw std::runtime_error(failure);
  for (int k = 0; k < n; ++k)
    if (!got[k]) throw std::runtime_error("worker pool: no result for item " + std::to_string(k));
  return out;
}

}  // namespace gnc::ocp
