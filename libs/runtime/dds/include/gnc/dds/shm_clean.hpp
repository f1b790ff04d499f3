// Removal of the Fast DDS shared-memory files that crashed or killed processes left (a normal
// exit removes them). Fast DDS's files, and nothing else, are considered: a port
// (fastrtps_port<N>, fastrtps_port<N>_el, sem.fastrtps_port<N>_mutex) or a segment
// (fastrtps_<16 letters or digits>, fastrtps_<...>_el). A port or segment is removed, all its
// files together, only when no live process holds it:
//   - its "_el" lock file, if there is one, can be locked exclusively (what `fastdds shm clean`
//     checks; a SIGKILLed writer can leave a port or segment without its lock file), and
//   - no live process maps or holds open any of its files (/proc/<pid>/maps and
//     /proc/<pid>/fd, matched by device and inode; and the kernel grants a write lease on each,
//     which it does only when no other descriptor or map refers to the file), and
//   - for a port, no other process holds the lease of its domain (domain_lease.hpp: a launch
//     starting on that domain may be opening the port right now).
// When /proc does not show every process (another user's, or a supervisor that hides its maps
// even from root) and the lease cannot be asked for, files without a lock file are left alone.
// Files in use are never touched.
#pragma once

#include <optional>
#include <string>

#include "gnc/dds/domain_lease.hpp"

namespace gnc::dds {

struct ShmCleanReport {
  int segments_removed = 0;
  int ports_removed = 0;
  int files_removed = 0;  // of those segments and ports
  int in_use = 0;         // segments and ports left alone because a live process holds them
  int unknown = 0;        // left alone: no lock file, /proc did not show every process, no lease to ask
};

// domain_id: only the SHM ports of that domain (7400 + 250 * id ... + 249); segments are not
// tied to a domain, and any stale one is removed. proc_dir: where the processes are listed
// (tests), lock_dir: where the domain leases are (domain_lease.hpp).
ShmCleanReport clean_stale_shm(std::optional<int> domain_id = std::nullopt, const std::string& shm_dir = "/dev/shm",
                               const std::string& proc_dir = "/proc", const std::string& lock_dir = kLeaseLockDir);

// Removes every shared-memory port file of a domain (port, its _el lock and its semaphore),
// in use or not: only for a domain this process holds exclusively (a DomainLease) after all its
// participants have ended. A port whose owner died can be left without its _el file by the
// processes that wrote to it. Returns the files removed.
int remove_domain_ports(int domain_id, const std::string& shm_dir = "/dev/shm");

}  // namespace gnc::dds
