#include "gnc/mcap/compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <memory>

#include "gnc/mcap/error.hpp"

namespace gnc::mcap {
namespace {

[[noreturn]] void fail(const std::string& file, uint64_t offset, const std::string& what) {
  throw Error(file + ": offset " + std::to_string(offset) + ": " + what);
}

std::vector<uint8_t> lz4_compress(int level, const uint8_t* src, size_t size) {
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = size;  // lets readers check the size before allocating
  prefs.compressionLevel = level > 0 ? level : 0;
  std::vector<uint8_t> out(LZ4F_compressFrameBound(size, &prefs));
  const size_t n = LZ4F_compressFrame(out.data(), out.size(), src, size, &prefs);
  if (LZ4F_isError(n)) throw Error(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<uint8_t> zstd_compress(int level, const uint8_t* src, size_t size) {
  std::vector<uint8_t> out(ZSTD_compressBound(size));
  const size_t n = ZSTD_compress(out.data(), out.size(), src, size, level != 0 ? level : 1);
  if (ZSTD_isError(n)) throw Error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

struct Lz4Context {
  LZ4F_dctx* ctx = nullptr;
  ~Lz4Context() { LZ4F_freeDecompressionContext(ctx); }
};

std::vector<uint8_t> lz4_decompress(const uint8_t* src, size_t size, uint64_t expected,
                                    const std::string& file, uint64_t offset) {
  Lz4Context d;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&d.ctx, LZ4F_VERSION)))
    throw Error("lz4: cannot create a decompression context");
  LZ4F_frameInfo_t info{};
  size_t consumed = size;
  size_t rc = LZ4F_getFrameInfo(d.ctx, &info, src, &consumed);
  if (LZ4F_isError(rc))
    fail(file, offset, std::string("bad lz4 frame header: ") + LZ4F_getErrorName(rc));
  if (info.contentSize != 0 && info.contentSize != expected)
    fail(file, offset, "lz4 frame declares " + std::to_string(info.contentSize) +
                           " bytes, chunk uncompressed_size is " + std::to_string(expected));
  std::vector<uint8_t> out(static_cast<size_t>(expected));
  size_t in_pos = consumed;
  size_t out_pos = 0;
  while (rc != 0) {
    size_t in_n = size - in_pos;
    size_t out_n = out.size() - out_pos;
    if (in_n == 0) fail(file, offset, "lz4 frame is truncated");
    rc = LZ4F_decompress(d.ctx, out.data() + out_pos, &out_n, src + in_pos, &in_n, nullptr);
    if (LZ4F_isError(rc)) fail(file, offset, std::string("lz4: ") + LZ4F_getErrorName(rc));
    in_pos += in_n;
    out_pos += out_n;
    if (rc != 0 && in_n == 0 && out_n == 0)
      fail(file, offset, "lz4 frame holds more than uncompressed_size " + std::to_string(expected));
  }
  if (out_pos != expected || in_pos != size)
    fail(file, offset, "lz4 frame gives " + std::to_string(out_pos) + " bytes in " +
                           std::to_string(in_pos) + " of " + std::to_string(size) +
                           ", chunk uncompressed_size is " + std::to_string(expected));
  return out;
}

std::vector<uint8_t> zstd_decompress(const uint8_t* src, size_t size, uint64_t expected,
                                     const std::string& file, uint64_t offset) {
  // The first frame's declared size must fit, and equal the chunk's size if it is the only frame.
  const unsigned long long declared = ZSTD_getFrameContentSize(src, size);
  if (declared == ZSTD_CONTENTSIZE_ERROR) fail(file, offset, "bad zstd frame header");
  const bool single = ZSTD_findFrameCompressedSize(src, size) == size;
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN &&
      (declared > expected || (single && declared != expected)))
    fail(file, offset, "zstd frame declares " + std::to_string(declared) +
                           " bytes, chunk uncompressed_size is " + std::to_string(expected));
  std::vector<uint8_t> out(static_cast<size_t>(expected));
  const size_t n = ZSTD_decompress(out.data(), out.size(), src, size);
  if (ZSTD_isError(n)) fail(file, offset, std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != expected)
    fail(file, offset, "zstd frames give " + std::to_string(n) +
                           " bytes, chunk uncompressed_size is " + std::to_string(expected));
  return out;
}

}  // namespace

std::vector<uint8_t> compress(Compression c, int level, const uint8_t* src, size_t size) {
  switch (c) {
    case Compression::Lz4: return lz4_compress(level, src, size);
    case Compression::Zstd: return zstd_compress(level, src, size);
    case Compression::None: break;
  }
  return std::vector<uint8_t>(src, src + size);
}

std::vector<uint8_t> decompress(const std::string& compression, const uint8_t* src, size_t size,
                                uint64_t uncompressed_size, const std::string& file,
                                uint64_t offset) {
  if (uncompressed_size > kMaxChunkBytes)
    fail(file, offset, "chunk uncompressed_size " + std::to_string(uncompressed_size) +
                           " exceeds the limit of " + std::to_string(kMaxChunkBytes));
  if (compression.empty()) {
    if (size != uncompressed_size)
      fail(file, offset, "uncompressed chunk holds " + std::to_string(size) +
                             " bytes, uncompressed_size says " + std::to_string(uncompressed_size));
    return std::vector<uint8_t>(src, src + size);
  }
  if (compression == "lz4") return lz4_decompress(src, size, uncompressed_size, file, offset);
  if (compression == "zstd") return zstd_decompress(src, size, uncompressed_size, file, offset);
  fail(file, offset, "unsupported chunk compression '" + compression + "'");
}

}  // namespace gnc::mcap
