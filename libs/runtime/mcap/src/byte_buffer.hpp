// Little-endian serialisation into a growing byte vector (MCAP primitive types).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace gnc::mcap {

class ByteBuffer {
 public:
  std::vector<uint8_t> bytes;

  void u8(uint8_t v) { bytes.push_back(v); }
  void u16(uint16_t v) { le(v, 2); }
  void u32(uint32_t v) { le(v, 4); }
  void u64(uint64_t v) { le(v, 8); }
  void raw(const uint8_t* p, size_t n) { bytes.insert(bytes.end(), p, p + n); }
  // String and Bytes: uint32 length prefix.
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    raw(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  void blob32(const std::vector<uint8_t>& b) {
    u32(static_cast<uint32_t>(b.size()));
    raw(b.data(), b.size());
  }
  // Placeholders patched once the length is known.
  size_t reserve(size_t n) {
    const size_t at = bytes.size();
    bytes.resize(at + n);
    return at;
  }
  void patch_u32(size_t at, uint32_t v) { patch(at, v, 4); }
  void patch_u64(size_t at, uint64_t v) { patch(at, v, 8); }
  size_t size() const { return bytes.size(); }
  void clear() { bytes.clear(); }

 private:
  void le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void patch(size_t at, uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes[at + i] = static_cast<uint8_t>(v >> (8 * i));
  }
};

}  // namespace gnc::mcap
