// Removal of stale Fast DDS shared-memory files after a crash (a normal exit removes them).
// The equivalent of `fastdds shm clean`, restricted to one domain's ports if asked: a segment
// (fastrtps_<id>, fastrtps_<id>_el) or a port (fastrtps_port<N>, fastrtps_port<N>_el,
// sem.fastrtps_port<N>_mutex) is stale when its "_el" lock file can be locked exclusively,
// i.e. no live process holds it. Files in use are never touched.
#pragma once

#include <optional>
#include <string>

namespace gnc::dds {

struct ShmCleanReport {
  int segments_removed = 0;
  int ports_removed = 0;
  int in_use = 0;  // segments and ports left alone because a process holds them
};

// domain_id: only the SHM ports of that domain (7400 + 250 * id ... + 249); segments are not
// tied to a domain, and any stale one is removed.
ShmCleanReport clean_stale_shm(std::optional<int> domain_id = std::nullopt,
                               const std::string& shm_dir = "/dev/shm");

// Removes every shared-memory port file of a domain (port, its _el lock and its semaphore),
// in use or not: only for a domain this process holds exclusively (a DomainLease) after all its
// participants have ended. A port whose owner died can be left without its _el file by the
// processes that wrote to it, which clean_stale_shm cannot judge. Returns the files removed.
int remove_domain_ports(int domain_id, const std::string& shm_dir = "/dev/shm");

}  // namespace gnc::dds
