#include "gnc/input_file/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace gnc::input_file {
namespace {

constexpr std::uint64_t kMiB = 1024ull * 1024ull;

// What a path that is not a regular file is, for the message.
const char* file_type(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

std::string size_text(std::uint64_t bytes) {
  char b[64];
  if (bytes < kMiB) {
    std::snprintf(b, sizeof b, "%llu bytes", static_cast<unsigned long long>(bytes));
  } else {
    std::snprintf(b, sizeof b, "%.1f MiB", static_cast<double>(bytes) / static_cast<double>(kMiB));
  }
  return b;
}

}  // namespace

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Scenario: return "scenario file";
    case Kind::Table: return "table file";
    case Kind::Catalog: return "catalog file";
    case Kind::Recording: return "recording";
  }
  return "input file";
}

std::uint64_t max_bytes(Kind kind) {
  switch (kind) {
    case Kind::Scenario: return 1 * kMiB;       // a scenario is a few kB
    case Kind::Table: return 16 * kMiB;         // a table of some 100000 rows
    case Kind::Catalog: return 1024 * kMiB;     // the default catalog is about 30 MB
    case Kind::Recording: return 4096 * kMiB;   // a recording is loaded whole by gnc replay
  }
  return 0;
}

std::string limit_text(Kind kind) {
  const std::uint64_t m = max_bytes(kind) / kMiB;
  return m >= 1024 && m % 1024 == 0 ? std::to_string(m / 1024) + " GiB" : std::to_string(m) + " MiB";
}

File::File(const std::string& path, Kind kind) : path_(path), kind_(kind) {
  // O_NONBLOCK: opening a FIFO does not wait for a writer; the type is checked before any read.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) throw Error(path, std::string("cannot open the ") + kind_name(kind) + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    ::close(fd_);
    throw Error(path, std::string("cannot stat the ") + kind_name(kind) + ": " + std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw Error(path, std::string(file_type(st.st_mode)) + ", not a regular file: refused as a " + kind_name(kind));
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
  if (size_ > max_bytes(kind)) {
    ::close(fd_);
    throw Error(path, size_text(size_) + ", larger than the " + limit_text(kind) + " a " + kind_name(kind) +
                          " may have");
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

File::~File() {
  if (fd_ >= 0) ::close(fd_);
}

std::string File::read_all() const {
  std::string out(static_cast<size_t>(size_), '\0');
  std::uint64_t done = 0;
  while (true) {
    if (done == out.size()) {
      if (out.size() >= max_bytes(kind_)) {  // grew since it was opened: stop at the limit
        char probe;
        if (::pread(fd_, &probe, 1, static_cast<off_t>(done)) > 0)
          throw Error(path_, std::string("grew beyond the ") + limit_text(kind_) + " a " + kind_name(kind_) +
                                 " may have while it was read");
        break;
      }
      out.resize(std::min<std::uint64_t>(max_bytes(kind_), out.size() + 65536));
    }
    const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path_, std::string("read failed: ") + std::strerror(errno));
    }
    if (n == 0) break;
    done += static_cast<std::uint64_t>(n);
  }
  out.resize(static_cast<size_t>(done));
  return out;
}

std::string read(const std::string& path, Kind kind) { return File(path, kind).read_all(); }

}  // namespace gnc::input_file
