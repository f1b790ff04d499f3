// A read-only byte source read by offset: a file (pread) or a buffer in memory (for fuzzing and
// for callers that hold the bytes already). read() refuses any range past the end, so a corrupt
// offset or length gives a clear "truncated" error, never a huge allocation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gnc::mcap {

class InputFile {
 public:
  // Opens a regular file; throws Error naming the path otherwise.
  explicit InputFile(const std::string& path);
  // Reads from `bytes`; `name` stands for the path in error messages.
  InputFile(std::string name, std::vector<uint8_t> bytes);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // `what` names the record or field in the error message.
  std::vector<uint8_t> read(uint64_t offset, uint64_t length, const char* what) const;

 private:
  int fd_ = -1;  // -1: the bytes are in memory_
  std::vector<uint8_t> memory_;
  uint64_t size_ = 0;
  std::string path_;
};

}  // namespace gnc::mcap
