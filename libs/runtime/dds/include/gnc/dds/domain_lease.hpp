// Domain-id leases: every live launch holds its DDS domain id alone, so that parallel runs on
// one host never see each other's samples, whether the id is picked (`auto`) or fixed by the
// scenario (transport.domain_id).
//
// The lease of id d is an exclusive flock() on <lock_dir>/gnc-dds-domain-<d>.lock. `auto` takes
// ids from [kLeaseFirstDomain, kLeaseFirstDomain + kLeaseDomainCount): the search starts at an
// index hashed from the pid and takes the first id it can lock. A fixed id takes the same lock
// file, so a fixed launch and an `auto` launch exclude each other too. The lock lives as long as
// the DomainLease (and dies with the process, so a crash never leaks an id); the descriptor is
// close-on-exec, so child processes do not hold it. A refused lease names who holds the lock
// (/proc/locks: the pid of the flock() owner, and its command line).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace gnc::dds {

inline constexpr int kLeaseFirstDomain = 100;
inline constexpr int kLeaseDomainCount = 100;  // ids 100..199; 0..99 and 200..232 stay free
inline constexpr const char* kLeaseLockDir = "/tmp";

// A lease that cannot be taken: every id of the range held, or the fixed id held. what() names
// the lock files and their holders.
class DomainLeaseRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A process holding a lock file: its pid and what it runs (its command line, arguments joined
// by spaces; empty when /proc does not say).
struct LockHolder {
  int pid = 0;
  std::string command;
  std::string text() const;  // "pid 123 (gnc launch a.yaml)"
};

// The processes holding a flock() on the file (from /proc/locks, matched by device and inode).
std::vector<LockHolder> lock_holders(const std::string& path);

// The lock file of domain id d in lock_dir.
std::string lease_lock_path(int domain_id, const std::string& lock_dir = kLeaseLockDir);

class DomainLease {
 public:
  // `auto`: a free id of the range. Throws DomainLeaseRefused when every id is held (naming
  // the holders), std::runtime_error when lock_dir is unusable.
  static DomainLease acquire(const std::string& lock_dir = kLeaseLockDir);
  // A fixed id (0..kMaxDomainId). Throws DomainLeaseRefused naming the holder when it is held.
  static DomainLease acquire_fixed(int domain_id, const std::string& lock_dir = kLeaseLockDir);

  DomainLease(DomainLease&& o) noexcept;
  DomainLease& operator=(DomainLease&& o) noexcept;
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  ~DomainLease();

  int domain_id() const { return domain_id_; }
  void release();  // gives the id back now (the destructor does it otherwise)

 private:
  DomainLease(int domain_id, int fd) : domain_id_(domain_id), fd_(fd) {}
  int domain_id_ = -1;
  int fd_ = -1;
};

}  // namespace gnc::dds
