// A read-only byte source read by offset: a file (pread) or a buffer in memory (for fuzzing and
// for callers that hold the bytes already). read() refuses any range past the end, so a corrupt
// offset or length gives a clear "truncated" error, never a huge allocation. A file is opened
// through gnc::input_file: a regular file within the recording size limit (a FIFO or a device is
// refused, not waited on).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gnc/input_file/input_file.hpp"

namespace gnc::mcap {

class InputFile {
 public:
  // Opens a regular file within the recording size limit; throws Error naming the path otherwise.
  explicit InputFile(const std::string& path);
  // Reads from `bytes`; `name` stands for the path in error messages.
  InputFile(std::string name, std::vector<uint8_t> bytes);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  // `what` names the record or field in the error message.
  std::vector<uint8_t> read(uint64_t offset, uint64_t length, const char* what) const;

 private:
  std::unique_ptr<input_file::File> file_;  // null: the bytes are in memory_
  int fd_ = -1;
  std::vector<uint8_t> memory_;
  uint64_t size_ = 0;
  std::string path_;
};

}  // namespace gnc::mcap
