// Domain-id leases: distinct while held, in the documented range, reusable after release; a fixed
// id takes the same lock as `auto`; a refused lease names the holder.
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
    std::string tmpl = (std::filesystem::temp_directory_path() / "gnc-dds-lease-test-XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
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

// "pid 123 (…/gnc_dds_tests …)": this process, by pid and command line.
std::string me() { return "pid " + std::to_string(getpid()) + " ("; }

TEST(DdsDomainLease, AllIdsTakenNamesTheLocksAndTheirHolder) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  std::vector<DomainLease> held;
  for (int i = 0; i < kLeaseDomainCount; ++i) held.push_back(DomainLease::acquire(dir));
  try {
    DomainLease::acquire(dir);
    FAIL() << "no exception";
  } catch (const DomainLeaseRefused& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("100..199"), std::string::npos) << what;
    EXPECT_NE(what.find(dir + "/gnc-dds-domain-<id>.lock"), std::string::npos) << what;
    EXPECT_NE(what.find("100-199: " + me()), std::string::npos) << what;  // one holder of them all
    EXPECT_NE(what.find("gnc_dds_tests"), std::string::npos) << what;
  }
  const int freed = held[5].domain_id();
  held[5].release();
  EXPECT_EQ(held[5].domain_id(), -1);
  EXPECT_EQ(DomainLease::acquire(dir).domain_id(), freed);
}

TEST(DdsDomainLease, AFixedIdIsRefusedWhileHeldNamingTheHolder) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  DomainLease first = DomainLease::acquire(dir);
  const int id = first.domain_id();
  try {
    DomainLease::acquire_fixed(id, dir);  // a second flock of the same file conflicts, even here
    FAIL() << "no exception";
  } catch (const DomainLeaseRefused& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("DDS domain " + std::to_string(id) + " is leased"), std::string::npos) << what;
    EXPECT_NE(what.find(lease_lock_path(id, dir) + " is held by " + me()), std::string::npos) << what;
  }
  ASSERT_EQ(lock_holders(lease_lock_path(id, dir)).size(), 1u);
  EXPECT_EQ(lock_holders(lease_lock_path(id, dir))[0].pid, getpid());
  first.release();
  EXPECT_TRUE(lock_holders(lease_lock_path(id, dir)).empty());
  EXPECT_EQ(DomainLease::acquire_fixed(id, dir).domain_id(), id);  // free again
}

TEST(DdsDomainLease, FixedAndAutoLeasesExcludeEachOther) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  DomainLease fixed = DomainLease::acquire_fixed(kLeaseFirstDomain + 42, dir);
  std::vector<DomainLease> autos;
  for (int i = 0; i < kLeaseDomainCount - 1; ++i) {
    autos.push_back(DomainLease::acquire(dir));
    EXPECT_NE(autos.back().domain_id(), fixed.domain_id());
  }
  EXPECT_THROW(DomainLease::acquire(dir), DomainLeaseRefused);
  autos.pop_back();
  EXPECT_THROW(DomainLease::acquire_fixed(kLeaseFirstDomain + 42, dir), DomainLeaseRefused);
  // Ids outside the lease range are leased the same way, and only the RTPS range is accepted.
  DomainLease low = DomainLease::acquire_fixed(7, dir);
  EXPECT_THROW(DomainLease::acquire_fixed(7, dir), DomainLeaseRefused);
  EXPECT_THROW(DomainLease::acquire_fixed(233, dir), std::invalid_argument);
}

TEST(DdsDomainLease, ALockFileThatIsASymlinkIsNotFollowed) {
  LeaseDir tmp;
  const std::string dir = tmp.path();
  const std::string target = dir + "/elsewhere";
  ASSERT_EQ(symlink(target.c_str(), lease_lock_path(9, dir).c_str()), 0);
  try {
    DomainLease::acquire_fixed(9, dir);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open " + lease_lock_path(9, dir)), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(target));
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
