// Shared-memory files: none left by a normal exit; stale ones of a crashed process removed by
// clean_stale_shm (also without their lock files), files in use and files not Fast DDS's never.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/shm_clean.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

namespace fs = std::filesystem;

// SHM port files of a domain (fastrtps_port<N>*, N in 7400 + 250 * domain + 0..249).
std::vector<std::string> port_files(int domain, const std::string& dir = "/dev/shm") {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    for (const std::string& p : {std::string("fastrtps_port"), std::string("sem.fastrtps_port")}) {
      if (name.rfind(p, 0) != 0) continue;
      const long port = std::atol(name.c_str() + p.size());
      if (port >= 7400 + 250L * domain && port < 7400 + 250L * (domain + 1)) out.push_back(name);
    }
  }
  return out;
}

// Fast DDS shared-memory files this process still maps (mappings of files another process
// has already deleted are not files left behind).
int mapped_shm_files() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  int n = 0;
  while (std::getline(maps, line)) {
    if (line.find("/dev/shm/fastrtps_") == std::string::npos) continue;
    if (line.find("(deleted)") != std::string::npos) continue;
    ++n;
  }
  return n;
}

DdsConfig config(int domain) {
  DdsConfig c;
  c.domain_id = domain;
  c.timeout_s = 5.0;
  return c;
}

TEST(DdsShm, NoFilesLeftAfterTheBusesAreDestroyed) {
  const int d = test::private_domain();
  {
    DdsBus a(config(d), "a");
    DdsBus b(config(d), "b");
    a.advertise(msg::Topic::TruthState);
    int got = 0;
    b.subscribe(msg::Topic::TruthState, [&](const msg::Message&) { ++got; });
    ASSERT_TRUE(a.wait_matched({msg::Topic::TruthState}, 1, 10.0));
    a.publish(msg::TruthState{});
    ASSERT_TRUE(b.poll(5.0));
    EXPECT_GT(mapped_shm_files(), 0);  // shared memory was in use
    EXPECT_FALSE(port_files(d).empty());
  }
  EXPECT_EQ(mapped_shm_files(), 0);
  EXPECT_EQ(port_files(d), std::vector<std::string>{});
}

TEST(DdsShm, StaleFilesOfACrashedProcessAreCleaned) {
  const int d = test::private_domain();
  const int peer = test::spawn_peer({"echo", std::to_string(d)});
  {
    DdsBus bus(config(d), "test");
    bus.advertise(msg::Topic::TruthState);
    ASSERT_TRUE(bus.wait_matched({msg::Topic::TruthState}, 1, 20.0));
    kill(peer, SIGKILL);
    EXPECT_EQ(test::wait_child(peer, 10.0), -1);
    bus.flush(0.1);  // the peer will never acknowledge
  }
  const std::vector<std::string> left = port_files(d);
  ASSERT_FALSE(left.empty()) << "the killed peer should have left its SHM port behind";
  const ShmCleanReport r = clean_stale_shm(d);
  EXPECT_GE(r.ports_removed, 1);
  EXPECT_EQ(port_files(d), std::vector<std::string>{});
}

void touch(const std::string& path) { std::ofstream(path) << "x"; }

TEST(DdsShm, CleanRemovesOnlyUnlockedFilesOfTheDomain) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "gnc-dds-shm-test-XXXXXX").string();
  const std::string dir = mkdtemp(tmpl.data());
  // Domain 1 owns ports 7650..7899, domain 2 ports 7900..8149.
  for (const char* f :
       {"fastrtps_port7661", "fastrtps_port7661_el", "sem.fastrtps_port7661_mutex",
        "fastrtps_port7911", "fastrtps_port7911_el", "fastrtps_port7663", "fastrtps_port7663_el",
        "fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "fastrtps_fedcba9876543210",
        "fastrtps_fedcba9876543210_el", "unrelated_el"}) {
    touch(dir + "/" + f);
  }
  // A live holder of port 7663 and of one segment.
  const int port_fd = open((dir + "/fastrtps_port7663_el").c_str(), O_RDWR);
  const int seg_fd = open((dir + "/fastrtps_fedcba9876543210_el").c_str(), O_RDWR);
  ASSERT_EQ(flock(port_fd, LOCK_SH), 0);
  ASSERT_EQ(flock(seg_fd, LOCK_SH), 0);

  const ShmCleanReport r = clean_stale_shm(1, dir, "/proc", dir);
  EXPECT_EQ(r.ports_removed, 1);
  EXPECT_EQ(r.segments_removed, 1);
  EXPECT_EQ(r.in_use, 2);
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  EXPECT_EQ(left,
            (std::set<std::string>{"fastrtps_port7911", "fastrtps_port7911_el", "fastrtps_port7663",
                                   "fastrtps_port7663_el", "fastrtps_fedcba9876543210",
                                   "fastrtps_fedcba9876543210_el", "unrelated_el"}));
  close(port_fd);
  close(seg_fd);
  EXPECT_EQ(clean_stale_shm(std::nullopt, dir, "/proc", dir).ports_removed, 2);  // all domains, now unlocked
  fs::remove_all(dir);
}


// A child process that runs hold() (opening, mapping or locking files) and then waits to be
// killed; the constructor returns once hold() has run.
class Holder {
 public:
  template <class F>
  explicit Holder(F hold) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      hold();
      const char c = 1;
      if (write(fds[1], &c, 1) != 1) _exit(1);
      for (;;) pause();
    }
    close(fds[1]);
    char c = 0;
    EXPECT_EQ(read(fds[0], &c, 1), 1);
    close(fds[0]);
  }
  pid_t pid() const { return pid_; }
  ~Holder() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }

 private:
  pid_t pid_ = -1;
};

// Files a SIGKILLed writer leaves without their lock file: removed when no live process maps or
// holds them and no other process holds the lease of the port's domain; never a file a live
// process holds, a file that is not Fast DDS's, or a port of a domain leased by a live launch.
TEST(DdsShm, CleanRemovesFilesWithoutLockFilesThatNoLiveProcessHolds) {
  char tmpl[] = "/tmp/gnc-dds-shm-test-XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string gone_port = "fastrtps_port7670", gone_sem = "sem.fastrtps_port7670_mutex",
                    gone_segment = "fastrtps_0011223344556677", open_here = "fastrtps_port7672",
                    mapped_here = "fastrtps_8899aabbccddeeff", open_elsewhere = "fastrtps_port7674",
                    mapped_elsewhere = "sem.fastrtps_port7676_mutex", leased = "fastrtps_port7911";
  const std::set<std::string> not_ours = {"fastrtps_port123456", "fastrtps_short", "fastrtps_0011223344556677.bak",
                                          "sem.fastrtps_port7670", "other_el"};
  for (const std::string& f : {gone_port, gone_sem, gone_segment, open_here, mapped_here, open_elsewhere,
                               mapped_elsewhere, leased})
    touch(dir + "/" + f);
  for (const std::string& f : not_ours) touch(dir + "/" + f);
  const auto map_file = [](const std::string& path) {
    const int fd = open(path.c_str(), O_RDONLY);
    void* m = mmap(nullptr, 1, PROT_READ, MAP_SHARED, fd, 0);
    close(fd);  // the mapping stays
    return m;
  };
  const int fd_here = open((dir + "/" + open_here).c_str(), O_RDONLY);
  void* map_here = map_file(dir + "/" + mapped_here);
  ASSERT_NE(map_here, MAP_FAILED);
  const Holder elsewhere([&] {
    if (open((dir + "/" + open_elsewhere).c_str(), O_RDONLY) < 0) _exit(1);
    if (map_file(dir + "/" + mapped_elsewhere) == MAP_FAILED) _exit(1);
  });
  // Domain 2 (ports 7900..8149) leased by another process.
  const std::string lease = lease_lock_path(2, dir);
  const Holder launch([&] {
    const int fd = open(lease.c_str(), O_RDWR | O_CREAT, 0600);
    if (fd < 0 || flock(fd, LOCK_EX) != 0) _exit(1);
  });

  // The processes of this test, seen through their real /proc entries: a host may hide other
  // processes' maps even from root (a supervisor as process 1), which the last check covers.
  const std::string proc = dir + "/proc";
  fs::create_directory(proc);
  for (pid_t pid : {getpid(), elsewhere.pid(), launch.pid()})
    fs::create_directory_symlink("/proc/" + std::to_string(pid), proc + "/" + std::to_string(pid));
  const ShmCleanReport r = clean_stale_shm(std::nullopt, dir, proc, dir);
  EXPECT_EQ(r.ports_removed, 1);
  EXPECT_EQ(r.segments_removed, 1);
  EXPECT_EQ(r.files_removed, 3);
  EXPECT_EQ(r.in_use, 5);
  EXPECT_EQ(r.unknown, 0);
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.insert(e.path().filename().string());
  std::set<std::string> expected = not_ours;
  expected.insert({"proc", open_here, mapped_here, open_elsewhere, mapped_elsewhere, leased, fs::path(lease).filename().string()});
  EXPECT_EQ(left, expected);

  // Processes /proc does not show (one whose descriptors cannot be read, one outside the view):
  // the kernel's lease still tells a lockless file they map from one nobody holds.
  fs::create_directories(proc + "/999999999");
  touch(proc + "/999999999/maps");
  touch(proc + "/999999999/fd");  // not a folder: unreadable
  const std::string hidden_map = "fastrtps_port7678";
  touch(dir + "/" + gone_port);
  touch(dir + "/" + hidden_map);
  const Holder hidden_holder([&] {
    if (map_file(dir + "/" + hidden_map) == MAP_FAILED) _exit(1);
  });
  const ShmCleanReport hidden = clean_stale_shm(std::nullopt, dir, proc, dir);
  EXPECT_EQ(hidden.ports_removed, 1);
  EXPECT_EQ(hidden.unknown, 0);
  EXPECT_FALSE(fs::exists(dir + "/" + gone_port));
  EXPECT_TRUE(fs::exists(dir + "/" + hidden_map));
  close(fd_here);
  munmap(map_here, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gnc::dds
