// Domain-id leases: distinct while held, in the documented range, reusable after release.
#include "gnc/dds/domain_lease.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>

namespace gnc::dds {
namespace {

// A lock directory of the test's own (tests run in parallel processes).
class LeaseDir {
 public:
  LeaseDir() {
    char tmpl[] = "/tmp/gnc-dds-lease-test-XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~LeaseDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(DdsDomainLease, LiveLeasesNeverShareAnId) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  std::vector<DomainLease> held;
  std::set<int> ids;
  for (int i = 0; i < 10; ++i) {
    held.push_back(DomainLease::acquire(dir));
    const int id = held.back().domain_id();
    EXPECT_GE(id, kLeaseFirstDomain);
    EXPECT_LT(id, kLeaseFirstDomain + kLeaseDomainCount);
    EXPECT_TRUE(ids.insert(id).second) << id;
  }
}

TEST(DdsDomainLease, AnotherProcessCannotTakeAHeldId) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  DomainLease mine = DomainLease::acquire(dir);
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    int id = -1;
    try {
      id = DomainLease::acquire(dir).domain_id();
    } catch (...) {
    }
    (void)!write(fds[1], &id, sizeof id);
    _exit(0);
  }
  int child_id = -2;
  ASSERT_EQ(read(fds[0], &child_id, sizeof child_id), static_cast<ssize_t>(sizeof child_id));
  waitpid(pid, nullptr, 0);
  close(fds[0]);
  close(fds[1]);
  EXPECT_GE(child_id, kLeaseFirstDomain);
  EXPECT_NE(child_id, mine.domain_id());
}

TEST(DdsDomainLease, AllIdsTakenIsAClearError) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  std::vector<DomainLease> held;
  for (int i = 0; i < kLeaseDomainCount; ++i) held.push_back(DomainLease::acquire(dir));
  EXPECT_THROW(DomainLease::acquire(dir), std::runtime_error);
  const int freed = held[5].domain_id();
  held[5].release();
  EXPECT_EQ(held[5].domain_id(), -1);
  EXPECT_EQ(DomainLease::acquire(dir).domain_id(), freed);
}

TEST(DdsDomainLease, UnusableDirectoryIsAClearError) {
  try {
    DomainLease::acquire("/nonexistent-gnc-dir");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-gnc-dir"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnc::dds
