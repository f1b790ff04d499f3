#include "gnc/dds/domain_lease.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace gnc::dds {

DomainLease DomainLease::acquire(const std::string& lock_dir) {
  // Knuth's multiplicative hash spreads consecutive pids over the range.
  const unsigned start =
      (static_cast<unsigned>(getpid()) * 2654435761u) % static_cast<unsigned>(kLeaseDomainCount);
  std::string last_error;
  for (int i = 0; i < kLeaseDomainCount; ++i) {
    const int id = kLeaseFirstDomain + static_cast<int>((start + i) % kLeaseDomainCount);
    const std::string path = lock_dir + "/gnc-dds-domain-" + std::to_string(id) + ".lock";
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) {
      last_error = path + ": " + std::strerror(errno);
      continue;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainLease(id, fd);
    close(fd);
  }
  throw std::runtime_error("gnc::dds::DomainLease: no free DDS domain id in " +
                           std::to_string(kLeaseFirstDomain) + ".." +
                           std::to_string(kLeaseFirstDomain + kLeaseDomainCount - 1) +
                           (last_error.empty() ? "" : " (last error: " + last_error + ")"));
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
