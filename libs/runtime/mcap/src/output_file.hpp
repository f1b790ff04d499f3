// An append-only POSIX file: every write is checked, and a failure throws Error naming the path
// and the errno text (ENOSPC, EACCES, EIO ...). It also keeps the write offset.
#pragma once

#include <cstdint>
#include <string>

namespace gnc::mcap {

class OutputFile {
 public:
  OutputFile() = default;
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Creates or truncates `path` (mode 0644).
  void open(const std::string& path);
  void write(const uint8_t* data, size_t size);
  void sync();  // fsync; not an error on devices that cannot sync (pipes, /dev/*)
  void close();
  bool is_open() const { return fd_ >= 0; }
  uint64_t offset() const { return offset_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* what, int err) const;
  int fd_ = -1;
  uint64_t offset_ = 0;
  std::string path_;
};

}  // namespace gnc::mcap
