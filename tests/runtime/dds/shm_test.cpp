// Shared-memory files: none left by a normal exit; stale ones of a crashed process removed by
// clean_stale_shm, files in use never.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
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

  const ShmCleanReport r = clean_stale_shm(1, dir);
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
  EXPECT_EQ(clean_stale_shm(std::nullopt, dir).ports_removed, 2);  // all domains, now unlocked
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gnc::dds
