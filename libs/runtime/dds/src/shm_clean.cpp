#include "gnc/dds/shm_clean.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gnc/dds/dds_config.hpp"

namespace gnc::dds {
namespace {

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return names;
  while (dirent* e = readdir(d)) names.emplace_back(e->d_name);
  closedir(d);
  return names;
}

bool all_of(const std::string& s, int (*pred)(int)) {
  for (unsigned char c : s) {
    if (!pred(c)) return false;
  }
  return !s.empty();
}

int is_digit(int c) { return std::isdigit(c); }
int is_lower_alnum(int c) { return std::isdigit(c) || std::islower(c); }

bool strip(std::string& s, const std::string& head, const std::string& tail) {
  if (s.size() < head.size() + tail.size() || s.compare(0, head.size(), head) != 0 ||
      s.compare(s.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  s = s.substr(head.size(), s.size() - head.size() - tail.size());
  return true;
}

// A port or segment: its files in shm_dir.
struct Group {
  long port = -1;  // -1: a segment
  std::vector<std::string> files;
  bool has_lock = false;
};

// Which group a file name belongs to ("port:<N>" or "segment:<id>"), or nullopt when the name is
// not one of Fast DDS's.
std::optional<std::pair<std::string, long>> group_of(const std::string& name, bool& is_lock) {
  is_lock = false;
  for (const char* tail : {"_el", ""}) {
    std::string n = name;
    if (strip(n, "fastrtps_port", tail) && n.size() <= 5 && all_of(n, is_digit)) {
      is_lock = *tail != '\0';
      return std::make_pair("port:" + n, std::stol(n));
    }
    n = name;
    if (strip(n, "fastrtps_", tail) && n.size() == 16 && all_of(n, is_lower_alnum)) {
      is_lock = *tail != '\0';
      return std::make_pair("segment:" + n, -1L);
    }
  }
  std::string n = name;
  if (strip(n, "sem.fastrtps_port", "_mutex") && n.size() <= 5 && all_of(n, is_digit))
    return std::make_pair("port:" + n, std::stol(n));
  return std::nullopt;
}

// SHM ports of domain d: 7400 + 250 d .. + 249 (as the UDP ports).
bool port_of_domain(long port, long d) { return port >= 7400 + 250 * d && port < 7400 + 250 * (d + 1); }

// True when a live process holds the lock file (as fastdds shm clean decides).
bool is_locked(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return true;  // cannot tell: leave it alone
  const bool locked = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);  // drops our lock, if we got it
  return locked;
}

// Whether another open file description (a descriptor or a memory map, of any process) refers to
// the file, asked of the kernel: a write lease is granted only when there is none
// (fcntl(2), F_SETLEASE). CannotTell when the lease cannot be asked for (not the file's owner
// without CAP_LEASE, leases disabled, a file that is not there to open).
enum class Openers { None, Some, CannotTell };

Openers other_openers(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return Openers::CannotTell;
  Openers o = Openers::CannotTell;
  if (fcntl(fd, F_SETLEASE, F_WRLCK) == 0) {
    o = Openers::None;
    fcntl(fd, F_SETLEASE, F_UNLCK);
  } else if (errno == EAGAIN) {
    o = Openers::Some;
  }
  close(fd);
  return o;
}

using FileId = std::pair<dev_t, ino_t>;

// The files on device dev that live processes map or hold open; complete is false when a
// process's maps or descriptors could not be read (it exists, but is not ours to look at).
struct Held {
  std::set<FileId> files;
  bool complete = true;
};

bool gone(int err) { return err == ENOENT || err == ESRCH; }

Held held_files(const std::string& proc_dir, dev_t dev) {
  Held held;
  for (const std::string& pid : list_dir(proc_dir)) {
    if (!all_of(pid, is_digit)) continue;
    const std::string dir = proc_dir + "/" + pid;
    // maps: "address perms offset major:minor inode path" (device numbers in hex).
    std::ifstream maps(dir + "/maps");
    if (!maps) {
      if (!gone(errno)) held.complete = false;
      continue;
    }
    std::string line;
    while (std::getline(maps, line)) {
      std::istringstream in(line);
      std::string address, perms, offset, device;
      unsigned long long inode = 0;
      if (!(in >> address >> perms >> offset >> device >> inode) || inode == 0) continue;
      unsigned major_no = 0, minor_no = 0;
      if (std::sscanf(device.c_str(), "%x:%x", &major_no, &minor_no) != 2) continue;
      if (makedev(major_no, minor_no) == dev) held.files.insert({dev, static_cast<ino_t>(inode)});
    }
    const std::string fd_dir = dir + "/fd";
    DIR* d = opendir(fd_dir.c_str());
    if (d == nullptr) {
      if (!gone(errno)) held.complete = false;
      continue;
    }
    while (dirent* e = readdir(d)) {
      struct stat st {};
      if (e->d_name[0] == '.' || stat((fd_dir + "/" + e->d_name).c_str(), &st) != 0) continue;
      if (st.st_dev == dev) held.files.insert({st.st_dev, st.st_ino});
    }
    closedir(d);
  }
  return held;
}

// Whether a process other than this one holds the lease of the domain whose SHM ports include
// port (7400 + 250 d .. + 249).
bool domain_leased_by_another(long port, const std::string& lock_dir) {
  const long d = (port - 7400) / 250;
  if (port < 7400 || d > kMaxDomainId) return false;
  for (const LockHolder& h : lock_holders(lease_lock_path(static_cast<int>(d), lock_dir)))
    if (h.pid != static_cast<int>(::getpid())) return true;
  return false;
}

}  // namespace

ShmCleanReport clean_stale_shm(std::optional<int> domain_id, const std::string& shm_dir, const std::string& proc_dir,
                               const std::string& lock_dir) {
  ShmCleanReport report;
  std::map<std::string, Group> groups;
  for (const std::string& name : list_dir(shm_dir)) {
    bool is_lock = false;
    const auto g = group_of(name, is_lock);
    if (!g) continue;
    if (domain_id && g->second >= 0 && !port_of_domain(g->second, *domain_id)) continue;  // segments: no domain
    Group& group = groups[g->first];
    group.port = g->second;
    group.files.push_back(name);
    group.has_lock = group.has_lock || is_lock;
  }
  if (groups.empty()) return report;
  struct stat dir_st {};
  if (stat(shm_dir.c_str(), &dir_st) != 0) return report;
  const Held held = held_files(proc_dir, dir_st.st_dev);
  for (const auto& [key, group] : groups) {
    const std::string base = key.substr(key.find(':') + 1);
    const std::string lock = shm_dir + "/" + (group.port >= 0 ? "fastrtps_port" : "fastrtps_") + base + "_el";
    bool in_use = group.has_lock && is_locked(lock);
    bool kernel_says_free = true;  // the kernel knows of no other opener of any file of the group
    for (const std::string& f : group.files) {
      const std::string path = shm_dir + "/" + f;
      struct stat st {};
      if (!in_use && lstat(path.c_str(), &st) == 0 && held.files.count({st.st_dev, st.st_ino})) in_use = true;
      if (in_use) break;
      const Openers o = other_openers(path);
      in_use = o == Openers::Some;
      kernel_says_free = kernel_says_free && o == Openers::None;
    }
    if (!in_use && group.port >= 0) in_use = domain_leased_by_another(group.port, lock_dir);
    if (in_use) {
      ++report.in_use;
      continue;
    }
    // Without a lock file, a process /proc does not show might still hold the group, unless the
    // kernel says nobody has its files open or mapped.
    if (!group.has_lock && !held.complete && !kernel_says_free) {
      ++report.unknown;
      continue;
    }
    for (const std::string& f : group.files)
      if (std::remove((shm_dir + "/" + f).c_str()) == 0) ++report.files_removed;
    ++(group.port >= 0 ? report.ports_removed : report.segments_removed);
  }
  return report;
}

int remove_domain_ports(int domain_id, const std::string& shm_dir) {
  int removed = 0;
  for (const std::string& name : list_dir(shm_dir)) {
    bool is_lock = false;
    const auto g = group_of(name, is_lock);
    if (!g || g->second < 0 || !port_of_domain(g->second, domain_id)) continue;
    if (std::remove((shm_dir + "/" + name).c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace gnc::dds
