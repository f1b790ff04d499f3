#include "gnc/dds/shm_clean.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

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

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// True when a live process holds the lock file (as fastdds shm clean decides).
bool is_locked(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it alone
  const bool locked = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);  // drops our lock, if we got it
  return locked;
}

bool all_of(const std::string& s, int (*pred)(int)) {
  for (unsigned char c : s) {
    if (!pred(c)) return false;
  }
  return !s.empty();
}

int is_lower_alnum(int c) { return std::isdigit(c) || std::islower(c); }

}  // namespace

ShmCleanReport clean_stale_shm(std::optional<int> domain_id, const std::string& shm_dir) {
  ShmCleanReport report;
  const std::string prefix = "fastrtps_";
  const std::string port_prefix = "fastrtps_port";
  for (const std::string& name : list_dir(shm_dir)) {
    if (name.rfind(prefix, 0) != 0 || !ends_with(name, "_el")) continue;
    const std::string base = name.substr(0, name.size() - 3);  // without "_el"
    const std::string lock = shm_dir + "/" + name;
    if (base.rfind(port_prefix, 0) == 0) {
      const std::string digits = base.substr(port_prefix.size());
      if (!all_of(digits, [](int c) { return std::isdigit(c); }) || digits.size() > 5) continue;
      const long port = std::stol(digits);
      if (domain_id &&
          (port < 7400 + 250L * *domain_id || port >= 7400 + 250L * (*domain_id + 1))) {
        continue;
      }
      if (is_locked(lock)) {
        ++report.in_use;
        continue;
      }
      std::remove((shm_dir + "/" + base).c_str());
      std::remove((shm_dir + "/sem." + base + "_mutex").c_str());
      std::remove(lock.c_str());
      ++report.ports_removed;
    } else {
      const std::string id = base.substr(prefix.size());
      if (id.size() != 16 || !all_of(id, is_lower_alnum)) continue;
      if (is_locked(lock)) {
        ++report.in_use;
        continue;
      }
      std::remove((shm_dir + "/" + base).c_str());
      std::remove(lock.c_str());
      ++report.segments_removed;
    }
  }
  return report;
}

int remove_domain_ports(int domain_id, const std::string& shm_dir) {
  int removed = 0;
  const std::string port_prefix = "fastrtps_port";
  for (const std::string& name : list_dir(shm_dir)) {
    // fastrtps_port<N>, fastrtps_port<N>_el, sem.fastrtps_port<N>_mutex
    const std::size_t at = name.find(port_prefix);
    if (at != 0 && !(at == 4 && name.rfind("sem.", 0) == 0)) continue;
    std::size_t end = at + port_prefix.size();
    while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
    const std::string digits = name.substr(at + port_prefix.size(), end - at - port_prefix.size());
    const std::string rest = name.substr(end);
    if (digits.empty() || digits.size() > 5 || !(rest.empty() || rest == "_el" || rest == "_mutex")) continue;
    const long port = std::stol(digits);
    if (port < 7400 + 250L * domain_id || port >= 7400 + 250L * (domain_id + 1)) continue;
    if (std::remove((shm_dir + "/" + name).c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace gnc::dds
