// Every input file (scenario, tables, catalog, recording) is opened here: only a regular file is
// accepted (a directory, a FIFO or a device such as /dev/zero is refused without blocking on it or
// reading it), and its size is checked against the limit of its kind before a byte is read
// (docs/scenario.md, "Input files"). Errors throw input_file::Error naming the path.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace gnc::input_file {

enum class Kind { Scenario, Table, Catalog, Recording };

const char* kind_name(Kind kind);        // "scenario file", "table file", ...
std::uint64_t max_bytes(Kind kind);      // the size limit of the kind
std::string limit_text(Kind kind);       // e.g. "1 MiB"

class Error : public std::runtime_error {
 public:
  Error(std::string path, std::string reason)
      : std::runtime_error(path + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // the message without the path

 private:
  std::string path_;
  std::string reason_;
};

// An open regular file within its kind's limit; closed when destroyed.
class File {
 public:
  File(const std::string& path, Kind kind);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  int fd() const { return fd_; }
  std::uint64_t size() const { return size_; }  // at open
  const std::string& path() const { return path_; }
  // The whole content; refuses a file that grew beyond the limit since it was opened.
  std::string read_all() const;

 private:
  std::string path_;
  Kind kind_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// File(path, kind).read_all().
std::string read(const std::string& path, Kind kind);

}  // namespace gnc::input_file
