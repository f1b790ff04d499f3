// Domain-id allocation for launches: every live launch holds its own DDS domain id, so that
// parallel runs on one host never see each other's samples.
//
// Ids are taken from [kLeaseFirstDomain, kLeaseFirstDomain + kLeaseDomainCount): the search
// starts at an index hashed from the pid and takes the first id whose lock file
// <lock_dir>/gnc-dds-domain-<id>.lock it can flock() exclusively. The lock lives as long as
// the DomainLease (and dies with the process, so a crash never leaks an id); the descriptor is
// close-on-exec, so child processes do not hold it.
#pragma once

#include <string>

namespace gnc::dds {

inline constexpr int kLeaseFirstDomain = 100;
inline constexpr int kLeaseDomainCount = 100;  // ids 100..199; 0..99 and 200..232 stay free

class DomainLease {
 public:
  // Throws std::runtime_error when every id of the range is taken or lock_dir is unusable.
  static DomainLease acquire(const std::string& lock_dir = "/tmp");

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
