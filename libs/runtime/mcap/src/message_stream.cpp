// Log-time ordered merge over chunks: chunks are opened in order of their start time, and a
// chunk is opened before any message later than its start time is handed out, so overlapping
// chunks still merge correctly. Memory: the messages of the chunks open at once.
#include <algorithm>

#include "byte_cursor.hpp"
#include "gnc/mcap/error.hpp"
#include "reader_state.hpp"
#include "record_codec.hpp"

namespace gnc::mcap {
namespace {

struct Unit {
  uint64_t start_time = 0;
  uint64_t offset = 0;
  uint64_t length = 0;  // chunk record size; 0 for a loose message record
  bool chunk = true;
};

struct Pending {
  uint64_t log_time;
  uint64_t unit;  // file offset of the chunk or loose message: ties go in file order
  uint64_t index;
  Message message;
};

// Heap order: smallest (log_time, unit, index) on top.
bool later(const Pending& a, const Pending& b) {
  if (a.log_time != b.log_time) return a.log_time > b.log_time;
  if (a.unit != b.unit) return a.unit > b.unit;
  return a.index > b.index;
}

Message read_loose_message(const InputFile& f, uint64_t offset) {
  const std::vector<uint8_t> p = f.read(offset, kRecordPrefix, "message record");
  ByteCursor pc(f.path(), offset, p.data(), p.size());
  pc.u8("record opcode");
  const uint64_t len = pc.u64("record length");
  const std::vector<uint8_t> b = f.read(offset + kRecordPrefix, len, "message record");
  ByteCursor c(f.path(), offset + kRecordPrefix, b.data(), b.size());
  return decode_message(c);
}

}  // namespace

struct MessageStream::State {
  const Reader::State* reader = nullptr;
  Catalog catalog;
  std::vector<Unit> units;
  size_t next_unit = 0;
  std::vector<Pending> heap;

  void open(size_t u) {
    const Unit& unit = units[u];
    const InputFile& f = reader->file;
    if (!unit.chunk) {
      Message m = read_loose_message(f, unit.offset);
      heap.push_back({m.log_time, unit.offset, 0, std::move(m)});
      std::push_heap(heap.begin(), heap.end(), later);
      return;
    }
    std::vector<Message> msgs = read_chunk(f, unit.offset, unit.length, catalog);
    for (size_t i = 0; i < msgs.size(); ++i) {
      if (msgs[i].log_time < unit.start_time)
        throw Error(f.path() + ": chunk at offset " + std::to_string(unit.offset) +
                    ": message log_time before the chunk index's start time");
      const uint64_t t = msgs[i].log_time;
      heap.push_back({t, unit.offset, i, std::move(msgs[i])});
      std::push_heap(heap.begin(), heap.end(), later);
    }
  }
};

MessageStream::MessageStream(const Reader& reader) : s_(std::make_unique<State>()) {
  const Reader::State& r = *reader.s_;
  s_->reader = &r;
  s_->catalog = r.catalog;
  for (const ChunkIndex& ci : r.chunks)
    s_->units.push_back({ci.message_start_time, ci.chunk_start_offset, ci.chunk_length, true});
  for (uint64_t off : r.loose_messages) {
    const Message m = read_loose_message(r.file, off);
    s_->units.push_back({m.log_time, off, 0, false});
  }
  std::stable_sort(s_->units.begin(), s_->units.end(), [](const Unit& a, const Unit& b) {
    return a.start_time != b.start_time ? a.start_time < b.start_time : a.offset < b.offset;
  });
}

MessageStream::~MessageStream() = default;
MessageStream::MessageStream(MessageStream&&) noexcept = default;

bool MessageStream::next(Message& out) {
  State& s = *s_;
  while (s.next_unit < s.units.size() &&
         (s.heap.empty() || s.units[s.next_unit].start_time <= s.heap.front().log_time)) {
    s.open(s.next_unit++);
  }
  if (s.heap.empty()) return false;
  std::pop_heap(s.heap.begin(), s.heap.end(), later);
  out = std::move(s.heap.back().message);
  s.heap.pop_back();
  return true;
}

}  // namespace gnc::mcap
