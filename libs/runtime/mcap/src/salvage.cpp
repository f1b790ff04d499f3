#include "salvage.hpp"

#include <algorithm>

#include "byte_cursor.hpp"
#include "data_scanner.hpp"
#include "gnc/mcap/compression.hpp"
#include "gnc/mcap/crc32.hpp"
#include "gnc/mcap/error.hpp"
#include "metadata_codec.hpp"
#include "record_codec.hpp"
#include "summary.hpp"

namespace gnc::mcap {
namespace {

std::string at(uint64_t offset) { return "offset " + std::to_string(offset) + ": "; }

bool is_checkable(uint8_t op) {
  return op == static_cast<uint8_t>(Opcode::Schema) || op == static_cast<uint8_t>(Opcode::Channel) ||
         op == static_cast<uint8_t>(Opcode::Metadata);
}

// The check record at `offset`, if there is one: sets crc and the offset after it.
bool check_record_at(const InputFile& f, uint64_t offset, uint32_t& crc, uint64_t& end) {
  if (f.size() - offset < kRecordPrefix) return false;
  const RecordPrefix p = read_prefix(f, offset, "check record");
  if (p.opcode != static_cast<uint8_t>(Opcode::RecordCrc) || p.length > 64) return false;
  const std::vector<uint8_t> b = f.read(offset + kRecordPrefix, p.length, "check record");
  ByteCursor c(f.path(), offset + kRecordPrefix, b.data(), b.size());
  end = offset + kRecordPrefix + p.length;
  return decode_record_crc(c, crc);
}

// A chunk record at `offset` whose CRC is stored and checks out, cheap tests first.
bool chunk_proves_itself(const InputFile& f, uint64_t offset, const RecordPrefix& p) {
  constexpr uint64_t kFixed = 8 + 8 + 8 + 4 + 4;  // times, size, CRC, compression length
  if (p.length < kFixed + 8) return false;
  const std::vector<uint8_t> head = f.read(offset + kRecordPrefix, kFixed, "chunk");
  ByteCursor h(f.path(), offset + kRecordPrefix, head.data(), head.size());
  const uint64_t start = h.u64("start"), end = h.u64("end"), size = h.u64("size");
  const uint32_t crc = h.u32("crc"), name = h.u32("compression");
  if (start > end || size > kMaxChunkBytes || crc == 0 || name > 4 || p.length < kFixed + name + 8)
    return false;
  const std::vector<uint8_t> b = f.read(offset + kRecordPrefix, p.length, "chunk");
  ByteCursor c(f.path(), offset + kRecordPrefix, b.data(), b.size());
  Catalog scratch;
  parse_chunk(f, offset, c, scratch, nullptr, false);
  return true;
}

// A record at `offset` that proves itself: a chunk with a good CRC, or a schema, channel or
// metadata record followed by an agreeing check record. Sets `end` past it (and its check).
bool proves_itself(const InputFile& f, uint64_t offset, uint64_t& end) {
  try {
    if (f.size() - offset < kRecordPrefix) return false;
    const RecordPrefix p = read_prefix(f, offset, "record");
    end = offset + kRecordPrefix + p.length;
    if (p.opcode == static_cast<uint8_t>(Opcode::Chunk)) return chunk_proves_itself(f, offset, p);
    uint32_t stored = 0;
    if (p.length > kMaxChunkBytes || !check_record_at(f, end, stored, end)) return false;
    const std::vector<uint8_t> b = f.read(offset + kRecordPrefix, p.length, "record");
    if (crc_update_record(0, p, b) != stored) return false;
    ByteCursor c(f.path(), offset + kRecordPrefix, b.data(), b.size());
    if (p.opcode == static_cast<uint8_t>(Opcode::Schema)) decode_schema(c);
    if (p.opcode == static_cast<uint8_t>(Opcode::Channel)) decode_channel(c);
    if (p.opcode == static_cast<uint8_t>(Opcode::Metadata)) decode_metadata(c);
    return true;
  } catch (const Error&) {
    return false;
  }
}

// The first offset >= from where a record proves itself; f.size() when there is none.
uint64_t resync(const InputFile& f, uint64_t from) {
  constexpr uint64_t kWindow = 1u << 20;
  for (uint64_t w = from; w < f.size(); w += kWindow) {
    const std::vector<uint8_t> buf = f.read(w, std::min(kWindow, f.size() - w), "data");
    for (size_t i = 0; i < buf.size(); ++i) {
      uint64_t end = 0;
      if ((buf[i] == static_cast<uint8_t>(Opcode::Chunk) || is_checkable(buf[i])) && proves_itself(f, w + i, end))
        return w + i;
    }
  }
  return f.size();
}

// The schemas and channels of a summary whose CRC is stored and verifies (else none).
void add_summary_copies(const InputFile& f, uint64_t header_end, SalvageScan& res) {
  try {
    const Footer ft = read_footer(f, header_end);
    if (ft.summary_start == 0 || ft.summary_crc == 0) return;
    const SummarySection sum = read_summary(f, header_end, ft);
    for (const auto& [id, s] : sum.catalog.schemas) res.checked_schemas.emplace(id, Copy<Schema>{s, "the summary"});
    for (const auto& [id, c] : sum.catalog.channels) res.checked_channels.emplace(id, Copy<Channel>{c, "the summary"});
  } catch (const Error&) {
    // No usable summary (an unfinished file has none): the chunks' copies remain.
  }
}

class Scan {
 public:
  explicit Scan(const InputFile& f) : f_(f) {}

  SalvageScan run() {
    uint64_t pos = 0;
    res_.header = read_header(f_, pos);
    add_summary_copies(f_, pos, res_);
    crc_ = crc32_update(0, f_.read(0, pos, "header").data(), pos);
    proven_end_ = pos;
    while (true) {
      if (pos >= f_.size()) {
        res_.stop_reason = "the file ends at offset " + std::to_string(f_.size()) + " without a data end record";
        break;
      }
      RecordPrefix p;
      std::vector<uint8_t> b;
      try {
        p = read_prefix(f_, pos, "record");
        if (p.opcode == static_cast<uint8_t>(Opcode::Header))
          throw Error(f_.path() + ": " + at(pos) + "second header record in the data section");
        b = f_.read(pos + kRecordPrefix, p.length, "record");
      } catch (const Error& e) {
        if (!resume(pos, e.what())) break;
        continue;
      }
      const auto op = static_cast<Opcode>(p.opcode);
      if (op == Opcode::Footer) break;  // a data section without a data end record
      if (op == Opcode::DataEnd) {
        ByteCursor c(f_.path(), pos + kRecordPrefix, b.data(), b.size());
        try {
          const uint32_t stored = decode_data_end(c);
          res_.data_crc_verified = contiguous_ && stored != 0 && stored == crc_;
        } catch (const Error&) {
        }
        break;
      }
      const uint64_t next = pos + kRecordPrefix + p.length;
      if (!record(pos, p, b, next)) {
        if (stopped_) break;
        continue;  // resumed elsewhere
      }
      crc_ = crc_update_record(crc_, p, b);
      pos = next;
    }
    return std::move(res_);
  }

 private:
  // Handles one framed record; false when it failed and reading resumed elsewhere (pos set) or
  // stopped (stopped_).
  bool record(uint64_t& pos, const RecordPrefix& p, const std::vector<uint8_t>& b, uint64_t next) {
    const auto op = static_cast<Opcode>(p.opcode);
    ByteCursor c(f_.path(), pos + kRecordPrefix, b.data(), b.size());
    const Pending was = pending_;
    pending_ = {};
    try {
      switch (op) {
        case Opcode::Schema: res_.schemas.push_back({decode_schema(c), pos}); break;
        case Opcode::Channel: res_.channels.push_back({decode_channel(c), pos}); break;
        case Opcode::Metadata: res_.metadata.push_back({decode_metadata(c), pos}); break;
        case Opcode::RecordCrc: {
          uint32_t stored = 0;
          if (decode_record_crc(c, stored) && was.check) {
            *was.check = stored == was.crc ? Check::Passed : Check::Failed;
            if (*was.check == Check::Passed) proven_end_ = next;
          }
          break;
        }
        case Opcode::Chunk: chunk(pos, p, c); break;
        case Opcode::Message: {
          const Message m = decode_message(c);
          res_.units.push_back({pos, kRecordPrefix + p.length, false, ""});
          res_.unverified.push_back(at(pos) + "message on channel " + std::to_string(m.channel_id) +
                                    " outside any chunk (no CRC)");
          break;
        }
        case Opcode::Attachment: {
          c.u64("attachment log_time");
          c.u64("attachment create_time");
          res_.dropped.push_back(at(pos) + "attachment '" + c.str("attachment name") +
                                 "' not kept (recovery keeps schemas, channels, metadata and messages)");
          break;
        }
        default: break;  // message indexes (rebuilt), unknown records
      }
    } catch (const Error& e) {
      if (op == Opcode::Chunk) ++res_.chunks_dropped;
      stopped_ = !resume(pos, e.what());
      return false;
    }
    if (op == Opcode::Schema) pending_ = {&res_.schemas.back().check, crc_update_record(0, p, b)};
    if (op == Opcode::Channel) pending_ = {&res_.channels.back().check, crc_update_record(0, p, b)};
    if (op == Opcode::Metadata) pending_ = {&res_.metadata.back().check, crc_update_record(0, p, b)};
    return true;
  }

  void chunk(uint64_t pos, const RecordPrefix& p, ByteCursor& c) {
    Catalog copies;
    ChunkView v;
    parse_chunk(f_, pos, c, copies, &v, false);
    const std::string where = "the chunk at offset " + std::to_string(pos);
    if (v.uncompressed_crc != 0) {
      for (const auto& [id, s] : copies.schemas) res_.checked_schemas.emplace(id, Copy<Schema>{s, where});
      for (const auto& [id, ch] : copies.channels) res_.checked_channels.emplace(id, Copy<Channel>{ch, where});
      proven_end_ = pos + kRecordPrefix + p.length;
    } else {
      res_.unverified.push_back(at(pos) + "chunk without a CRC");
    }
    res_.units.push_back({pos, kRecordPrefix + p.length, true, v.compression});
  }

  // A record at `pos` failed (`why`). Unproven records read since the last proven one are not
  // kept (the framing there may have gone astray); reading resumes at the first record at or
  // after the end of the last proven one (and after the last resumption) that proves itself.
  // False when there is none.
  bool resume(uint64_t& pos, const std::string& why) {
    contiguous_ = false;
    pending_ = {};
    forget_unproven_after(proven_end_);
    // Never the same place twice (each resumption starts past the previous one): no loop.
    const uint64_t next = resync(f_, std::max(proven_end_, resumed_at_ + 1));
    if (next >= f_.size()) {
      res_.dropped.push_back(why + "; no record after offset " + std::to_string(proven_end_) +
                             " checks out: the rest of the file is not kept");
      res_.stop_reason = why;
      return false;
    }
    res_.dropped.push_back(why + "; reading resumes at offset " + std::to_string(next) +
                           ", the next record that checks out");
    pos = next;
    resumed_at_ = next;
    return true;
  }

  // Drops what was taken from the region after `from` that no check covered.
  void forget_unproven_after(uint64_t from) {
    auto unproven = [from](const auto& x) { return x.offset >= from && x.check != Check::Passed; };
    auto forget = [&](auto& v, const char* what) {
      for (const auto& x : v)
        if (unproven(x))
          res_.dropped.push_back(at(x.offset) + what + " read before a defect and not checked: not kept");
      v.erase(std::remove_if(v.begin(), v.end(), unproven), v.end());
    };
    forget(res_.schemas, "schema");
    forget(res_.channels, "channel");
    forget(res_.metadata, "metadata record");
    auto loose = [from](const KeptUnit& u) { return !u.chunk && u.offset >= from; };
    res_.units.erase(std::remove_if(res_.units.begin(), res_.units.end(), loose), res_.units.end());
  }

  struct Pending {
    Check* check = nullptr;  // the record a following check record would check
    uint32_t crc = 0;
  };

  const InputFile& f_;
  SalvageScan res_;
  uint32_t crc_ = 0;          // running CRC of the data section, valid while contiguous_
  bool contiguous_ = true;
  bool stopped_ = false;
  uint64_t proven_end_ = 0;   // end of the last record that proved itself
  uint64_t resumed_at_ = 0;   // where reading last resumed
  Pending pending_;
};

}  // namespace

SalvageScan salvage_scan(const InputFile& f) { return Scan(f).run(); }

}  // namespace gnc::mcap
