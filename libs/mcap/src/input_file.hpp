// A read-only file read by offset (pread), or the bytes of a file already in memory. read()
// refuses any range past the end, so a corrupt offset or length gives a clear "truncated" error,
// never a huge allocation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gnc::mcap {

class InputFile {
 public:
  explicit InputFile(const std::string& path);
  // In memory: `name` stands for the file in every message.
  InputFile(const std::string& name, std::vector<uint8_t> bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // `what` names the record or field in the error message.
  std::vector<uint8_t> read(uint64_t offset, uint64_t length, const char* what) const;

 private:
  int fd_ = -1;  // -1: bytes_
  std::vector<uint8_t> bytes_;
  uint64_t size_ = 0;
  std::string path_;
};

}  // namespace gnc::mcap
