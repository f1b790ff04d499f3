#include "gnc/dds/domain_lease.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <utility>

#include "gnc/dds/dds_config.hpp"

namespace gnc::dds {

namespace {

std::string command_of(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string cmd((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  while (!cmd.empty() && cmd.back() == '\0') cmd.pop_back();
  for (char& c : cmd)
    if (c == '\0') c = ' ';
  constexpr std::size_t kMax = 200;
  if (cmd.size() > kMax) cmd = cmd.substr(0, kMax) + "...";
  return cmd;
}

// Opens (creating if need be) a lease lock file read-only: flock() needs no write access, so a
// lock file another user created (0644) still works. Symbolic links are refused.
int open_lock(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd >= 0 || errno != ENOENT) return fd;
  return ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
}

// The outcome of one attempt at a lock file: the locked descriptor, or why not.
struct Attempt {
  int fd = -1;
  bool unusable = false;  // the file cannot be opened (why says so); else held by why
  std::string why;
};

Attempt try_lock(const std::string& path) {
  for (int round = 0; round < 2; ++round) {
    const int fd = open_lock(path);
    if (fd < 0) return {-1, true, "cannot open " + path + ": " + std::strerror(errno)};
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return {fd, false, {}};
    ::close(fd);
    const std::vector<LockHolder> holders = lock_holders(path);
    if (holders.empty()) continue;  // released in between: try once more
    std::string why;
    for (const LockHolder& h : holders) why += (why.empty() ? "" : ", ") + h.text();
    return {-1, false, why};
  }
  return {-1, false, "a process not listed in /proc/locks"};
}

// "100-104, 107"
std::string ranges(const std::vector<int>& ids) {
  std::string out;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(ids[i]) + (j > i ? "-" + std::to_string(ids[j]) : "");
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string LockHolder::text() const {
  return "pid " + std::to_string(pid) + (command.empty() ? "" : " (" + command + ")");
}

std::vector<LockHolder> lock_holders(const std::string& path) {
  std::vector<LockHolder> out;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return out;
  // "1: FLOCK  ADVISORY  WRITE 18001 fe:00:10953308 0 EOF"; waiters carry "->" after the number.
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream in(line);
    std::string number, type, mode, access, dev_ino;
    int pid = 0;
    in >> number >> type;
    if (type == "->" || type != "FLOCK") continue;
    if (!(in >> mode >> access >> pid >> dev_ino)) continue;
    unsigned major_no = 0, minor_no = 0;
    unsigned long inode = 0;
    if (std::sscanf(dev_ino.c_str(), "%x:%x:%lu", &major_no, &minor_no, &inode) != 3) continue;
    if (inode != st.st_ino || major_no != major(st.st_dev) || minor_no != minor(st.st_dev)) continue;
    out.push_back({pid, command_of(pid)});
  }
  return out;
}

std::string lease_lock_path(int domain_id, const std::string& lock_dir) {
  return lock_dir + "/gnc-dds-domain-" + std::to_string(domain_id) + ".lock";
}

DomainLease DomainLease::acquire(const std::string& lock_dir) {
  // Knuth's multiplicative hash spreads consecutive pids over the range.
  const unsigned start =
      (static_cast<unsigned>(getpid()) * 2654435761u) % static_cast<unsigned>(kLeaseDomainCount);
  std::map<std::string, std::vector<int>> refused;  // why -> ids
  int unusable = 0;
  for (int i = 0; i < kLeaseDomainCount; ++i) {
    const int id = kLeaseFirstDomain + static_cast<int>((start + i) % kLeaseDomainCount);
    const Attempt a = try_lock(lease_lock_path(id, lock_dir));
    if (a.fd >= 0) return DomainLease(id, a.fd);
    unusable += a.unusable ? 1 : 0;
    refused[a.why].push_back(id);
  }
  const std::string range = std::to_string(kLeaseFirstDomain) + ".." +
                            std::to_string(kLeaseFirstDomain + kLeaseDomainCount - 1);
  if (unusable == kLeaseDomainCount)  // e.g. lock_dir missing: one reason is enough
    throw std::runtime_error("gnc::dds::DomainLease: no usable lease lock for " + range + ": " +
                             refused.begin()->first);
  std::string held;
  for (auto& [why, ids] : refused) {
    std::sort(ids.begin(), ids.end());
    held += "; " + ranges(ids) + ": " + why;
  }
  throw DomainLeaseRefused("no free DDS domain id in " + range + ", the lease locks " + lock_dir +
                           "/gnc-dds-domain-<id>.lock are held" + held);
}

DomainLease DomainLease::acquire_fixed(int domain_id, const std::string& lock_dir) {
  if (domain_id < 0 || domain_id > kMaxDomainId)
    throw std::invalid_argument("gnc::dds::DomainLease: domain id " + std::to_string(domain_id) +
                                " is outside 0.." + std::to_string(kMaxDomainId));
  const std::string path = lease_lock_path(domain_id, lock_dir);
  const Attempt a = try_lock(path);
  if (a.fd >= 0) return DomainLease(domain_id, a.fd);
  if (a.unusable) throw std::runtime_error("gnc::dds::DomainLease: " + a.why);
  throw DomainLeaseRefused("DDS domain " + std::to_string(domain_id) + " is leased: " + path + " is held by " + a.why);
}

DomainLease::DomainLease(DomainLease&& o) noexcept
    : domain_id_(std::exchange(o.domain_id_, -1)), fd_(std::exchange(o.fd_, -1)) {}

DomainLease& DomainLease::operator=(DomainLease&& o) noexcept {
  if (this != &o) {
    release();
    domain_id_ = std::exchange(o.domain_id_, -1);
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

DomainLease::~DomainLease() { release(); }

void DomainLease::release() {
  if (fd_ >= 0) close(fd_);  // closing the only descriptor drops the flock
  fd_ = -1;
  domain_id_ = -1;
}

}  // namespace gnc::dds
