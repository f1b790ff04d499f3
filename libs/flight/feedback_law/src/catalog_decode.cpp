#include <cstdio>

#include "catalog_format.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/wire/bytes.hpp"
#include "gnc/wire/crc32.hpp"

namespace gnc::feedback_law {

const char* to_string(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::Ok: return "ok";
    case DecodeStatus::Truncated: return "truncated";
    case DecodeStatus::BadMagic: return "not a catalog (bad magic)";
    case DecodeStatus::BadVersion: return "unsupported format version";
    case DecodeStatus::BadChecksum: return "corrupted (CRC-32 mismatch)";
    case DecodeStatus::InconsistentSizes: return "inconsistent sizes";
    case DecodeStatus::TrailingBytes: return "trailing bytes";
    case DecodeStatus::BadNumber: return "with a number that is not finite";
  }
  return "unknown";
}

namespace {

std::string number(unsigned long long v) {
  char b[32];
  std::snprintf(b, sizeof b, "%llu", v);
  return b;
}

// Pulls bytes from a ReadFn through a small buffer, counting the offset and the CRC of the
// payload. Errors are sticky: after the first one every read yields zeros and counts of 0.
class Reader {
 public:
  Reader(ReadFn read, void* ctx) : read_(read), ctx_(ctx) {}

  std::uint64_t offset() const { return offset_; }
  bool truncated() const { return truncated_; }
  bool failed() const { return failed_ || truncated_; }
  const std::string& error() const { return error_; }
  std::uint32_t crc() const { return crc_; }
  std::uint64_t remaining() const { return remaining_; }
  std::string field;  // name of the field being read, for messages

  // Raw bytes outside the payload accounting (header, trailing check).
  std::size_t raw(std::uint8_t* out, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
      if (pos_ == len_) {
        len_ = read_ ? read_(ctx_, buf_, sizeof buf_) : 0;
        pos_ = 0;
        if (len_ == 0) break;
      }
      const std::size_t k = n - got < len_ - pos_ ? n - got : len_ - pos_;
      for (std::size_t i = 0; i < k; ++i) out[got + i] = buf_[pos_ + i];
      pos_ += k;
      got += k;
    }
    offset_ += got;
    return got;
  }

  void begin_payload(std::uint64_t size) { remaining_ = size; }

  // Payload bytes: fails if the payload or the data end first.
  bool take(std::uint8_t* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = 0;
    if (failed()) return false;
    if (n > remaining_) {
      fail("runs past the end of the payload");
      return false;
    }
    return pull(out, n);
  }

  // Reads (and checksums) the rest of the payload, whatever happened before.
  void drain() {
    std::uint8_t b[256];
    while (remaining_ > 0 && !truncated_)
      pull(b, remaining_ < sizeof b ? static_cast<std::size_t>(remaining_) : sizeof b);
  }

  void fail(const std::string& what) {
    if (failed()) return;
    failed_ = true;
    error_ = "field '" + field + "' at byte " + number(offset_) + ": " + what;
  }

  std::uint8_t u8() {
    std::uint8_t b = 0;
    take(&b, 1);
    return b;
  }
  std::uint32_t u32() {
    std::uint8_t b[4];
    take(b, 4);
    return wire::Reader(b, 4).u32();
  }
  int i32() { return static_cast<int>(u32()); }
  double f64() {
    std::uint8_t b[8];
    take(b, 8);
    return wire::Reader(b, 8).f64();
  }
  // A count of elements of elem_bytes each that must fit in the remaining payload.
  std::size_t count(std::uint64_t elem_bytes) {
    const std::uint64_t n = u32();
    if (failed()) return 0;
    if (n * elem_bytes > remaining_) {
      fail("count " + number(n) + " exceeds the remaining payload of " + number(remaining_) + " bytes");
      return 0;
    }
    return static_cast<std::size_t>(n);
  }

 private:
  ReadFn read_;
  void* ctx_;
  std::uint8_t buf_[4096];
  std::size_t pos_ = 0, len_ = 0;
  std::uint64_t offset_ = 0, remaining_ = 0;
  std::uint32_t crc_ = 0;
  bool truncated_ = false, failed_ = false;

  bool pull(std::uint8_t* out, std::size_t n) {
    const std::size_t got = raw(out, n);
    crc_ = wire::crc32(out, got, crc_);
    remaining_ -= got;
    if (got < n) truncated_ = true;
    return got == n;
  }
  std::string error_;
};

// Storage for a count read from the file is reserved at once only up to kTrustedBytes: beyond,
// it grows as the bytes arrive, so a damaged count (or a payload size larger than the data)
// costs at most that much memory before the end of the data shows it; reading stops at the
// first failure.
constexpr std::size_t kTrustedBytes = std::size_t(1) << 20;

template <class T, class ReadOne>
void read_list(Reader& r, std::size_t n, std::vector<T>& v, ReadOne read_one) {
  v.clear();
  v.reserve(n < kTrustedBytes / sizeof(T) ? n : kTrustedBytes / sizeof(T));
  for (std::size_t i = 0; i < n && !r.failed(); ++i) {
    v.emplace_back();
    read_one(v.back(), i);
  }
}

void read_string(Reader& r, const char* name, std::string& s) {
  r.field = name;
  std::vector<char> chars;
  read_list(r, r.count(1), chars, [&](char& c, std::size_t) { c = static_cast<char>(r.u8()); });
  s.assign(chars.begin(), chars.end());
}

void read_doubles(Reader& r, const std::string& name, std::vector<double>& v) {
  r.field = name;
  read_list(r, r.count(8), v, [&](double& d, std::size_t) { d = r.f64(); });
}

void read_ints(Reader& r, const std::string& name, std::vector<int>& v) {
  r.field = name;
  read_list(r, r.count(4), v, [&](int& i, std::size_t) { i = r.i32(); });
}

// n doubles into an Eigen object of that size: directly when it is small, else through a list.
template <class Dense>
void read_dense(Reader& r, std::size_t n, Dense& m, Eigen::Index rows, Eigen::Index cols) {
  if (n <= kTrustedBytes / sizeof(double)) {
    m.resize(rows, cols);
    for (std::size_t i = 0; i < n; ++i) m.data()[i] = r.f64();
  } else {
    std::vector<double> v;
    read_list(r, n, v, [&](double& d, std::size_t) { d = r.f64(); });
    if (r.failed()) return;
    m = Eigen::Map<const Dense>(v.data(), rows, cols);
  }
  if (r.failed()) m = Dense();
}

void read_vec(Reader& r, const std::string& name, Eigen::VectorXd& v) {
  r.field = name;
  const std::size_t n = r.count(8);
  read_dense(r, n, v, static_cast<Eigen::Index>(n), 1);
}

void read_mat(Reader& r, const std::string& name, Eigen::MatrixXd& m) {
  r.field = name;
  const std::uint64_t rows = r.count(0);
  const std::uint64_t cols = r.count(0);
  if (!r.failed() && rows != 0 && cols > r.remaining() / 8 / rows)
    r.fail(number(rows) + " x " + number(cols) + " matrix exceeds the remaining payload");
  if (r.failed()) {
    m.resize(0, 0);
    return;
  }
  read_dense(r, static_cast<std::size_t>(rows * cols), m, static_cast<Eigen::Index>(rows),
             static_cast<Eigen::Index>(cols));  // column-major, as written
}

void read_layout(Reader& r, sensitivity::Layout& L) {
  r.field = "layout";
  L.nx = r.i32();
  L.nu = r.i32();
  L.nc = r.i32();
  L.n_initial = r.i32();
  L.n_final = r.i32();
  L.free_duration = r.u8() != 0;
  read_doubles(r, "layout.tau", L.tau);
  read_ints(r, "layout.nodes", L.nodes);
}

void read_data(Reader& r, const std::string& at, bool multipliers, sensitivity::SensitivityData& d) {
  read_vec(r, at + ".z0", d.z0);
  read_vec(r, at + ".p0", d.p0);
  read_vec(r, at + ".z_offset", d.z_offset);
  read_mat(r, at + ".dzdp", d.dzdp);
  read_mat(r, at + ".dzdq", d.dzdq);
  if (multipliers) {
    read_vec(r, at + ".mu0", d.mu0);
    read_mat(r, at + ".dmudp", d.dmudp);
    read_mat(r, at + ".dmudq", d.dmudq);
  }
  read_ints(r, at + ".active_constraints", d.active_constraints);
  r.field = at + ".active_bounds";
  read_list(r, r.count(13), d.active_bounds, [&](sensitivity::ActiveBound& b, std::size_t) {
    b.variable = r.i32();
    b.upper = r.u8() != 0;
    b.bound = r.f64();
  });
  r.field = at + ".activations";
  read_list(r, r.count(17), d.activations, [&](sensitivity::BoundActivation& b, std::size_t a) {
    r.field = at + ".activations";
    b.bound.variable = r.i32();
    b.bound.upper = r.u8() != 0;
    b.bound.bound = r.f64();
    read_vec(r, at + ".activations[" + number(a) + "].direction", b.direction);
  });
  r.field = at + ".n_eq";
  d.n_eq = r.i32();
  read_vec(r, at + ".z_lower", d.z_lower);
  read_vec(r, at + ".z_upper", d.z_upper);
  r.field = at + ".n_controls";
  d.n_controls = r.i32();
  d.nx = r.i32();
  d.defects_per_state = r.i32();
}

void read_payload(Reader& r, bool multipliers, Catalog& c) {
  read_string(r, "problem", c.problem);
  read_string(r, "metadata", c.metadata);
  read_layout(r, c.layout);
  r.field = "np";
  c.np = r.i32();
  c.nominal_duration = r.f64();
  read_doubles(r, "weights", c.weights);
  read_doubles(r, "dense_tau", c.dense_tau);
  read_mat(r, "dense_p", c.dense_p);
  r.field = "references";
  read_list(r, r.count(16), c.references, [&](Reference& ref, std::size_t i) {
    const std::string at = "references[" + number(i) + "]";
    r.field = at + ".tau";
    ref.tau = r.f64();
    ref.time = r.f64();
    read_data(r, at, multipliers, ref.data);
  });
  read_doubles(r, "nominal_tau", c.nominal_tau);
  read_mat(r, "nominal_u", c.nominal_u);
  read_mat(r, "nominal_x", c.nominal_x);
}

DecodeResult fail(Catalog& out, DecodeStatus s, const std::string& message) {
  out = Catalog{};
  return {s, std::string("catalog ") + to_string(s) + ": " + message};
}

}  // namespace

DecodeResult decode_stream(ReadFn read, void* context, Catalog& out) {
  out = Catalog{};
  Reader r(read, context);
  std::uint8_t h[detail::kHeaderSize];
  const std::size_t got = r.raw(h, sizeof h);
  if (got < sizeof h)
    return fail(out, DecodeStatus::Truncated, number(got) + " bytes, the header alone needs " + number(sizeof h));
  wire::Reader header(h, sizeof h);
  if (header.u32() != kCatalogMagic) return fail(out, DecodeStatus::BadMagic, "the first 4 bytes are not \"GNCS\"");
  const std::uint16_t version = header.u16();
  if (version != kCatalogVersion)
    return fail(out, DecodeStatus::BadVersion,
                "format version " + number(version) + ", this build reads version " + number(kCatalogVersion));
  const std::uint16_t flags = header.u16();
  const std::uint64_t payload_hi = header.u32();
  const std::uint64_t payload = payload_hi << 32 | header.u32();
  const std::uint32_t crc = header.u32();
  if (flags & ~detail::kFlagMultipliers)
    return fail(out, DecodeStatus::InconsistentSizes, "unknown header flags " + number(flags));

  r.begin_payload(payload);
  read_payload(r, (flags & detail::kFlagMultipliers) != 0, out);
  const bool parse_failed = r.failed();
  const std::string parse_error = r.error();
  const std::uint64_t unread = r.remaining();
  r.drain();
  if (r.truncated())
    return fail(out, DecodeStatus::Truncated,
                "the header announces " + number(payload) + " payload bytes, the data ends after " +
                    number(r.offset() - sizeof h));
  if (r.crc() != crc) return fail(out, DecodeStatus::BadChecksum, "CRC-32 of the " + number(payload) + " payload bytes differs from the header");
  if (parse_failed) return fail(out, DecodeStatus::InconsistentSizes, parse_error);
  if (unread > 0) return fail(out, DecodeStatus::InconsistentSizes, number(unread) + " payload bytes left unread");
  std::uint8_t extra;
  if (r.raw(&extra, 1) > 0) return fail(out, DecodeStatus::TrailingBytes, "data continues after the " + number(payload) + " payload bytes");
  const std::string problem = check_structure(out);
  if (!problem.empty()) return fail(out, DecodeStatus::InconsistentSizes, problem);
  const std::string number = check_numbers(out);
  if (!number.empty()) return fail(out, DecodeStatus::BadNumber, number);
  out.version = version;
  return {};
}

namespace {

struct Memory {
  const std::uint8_t* data;
  std::size_t size;
};

std::size_t read_memory(void* ctx, std::uint8_t* buffer, std::size_t n) {
  Memory& m = *static_cast<Memory*>(ctx);
  const std::size_t k = n < m.size ? n : m.size;
  for (std::size_t i = 0; i < k; ++i) buffer[i] = m.data[i];
  m.data += k;
  m.size -= k;
  return k;
}

}  // namespace

DecodeResult decode(const std::uint8_t* data, std::size_t size, Catalog& out) {
  Memory m{data, size};
  return decode_stream(&read_memory, &m, out);
}

}  // namespace gnc::feedback_law
