#include "common/matchlog/mcap_reader.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include "common/matchlog/crc32.h"
#include "common/matchlog/mcap_format.h"
#include "common/matchlog/zstd_codec.h"

namespace legged::matchlog {

using mcap::McapBytesIn;
using mcap::Opcode;

namespace {

// A chunk larger than this uncompressed is taken for a damaged size field.
constexpr uint64_t kMaxChunkBytes = 1ull << 30;

struct ChannelInfo {
  std::optional<RecordKind> kind;  // empty: not a record kind, skipped
  std::string encoding;
};

class Parser {
 public:
  Parser(const std::string& bytes, std::string name) : bytes_(bytes), name_(std::move(name)) {}

  Expected<std::vector<LogRecord>> run() {
    const size_t n = bytes_.size();
    const size_t magic_n = mcap::kMagicSize;
    if (n < magic_n || std::memcmp(bytes_.data(), mcap::kMagic, magic_n) != 0) {
      if (n < magic_n && std::memcmp(bytes_.data(), mcap::kMagic, n) == 0)
        return fail("truncated: " + std::to_string(n) + " bytes", 0);
      return fail("not an MCAP file (bad magic)", 0);
    }
    if (n < 2 * magic_n + mcap::kFooterRecordSize ||
        std::memcmp(bytes_.data() + n - magic_n, mcap::kMagic, magic_n) != 0) {
      return fail("truncated: no footer and end magic (was the writer stopped before it closed the log?)", n);
    }
    if (Status s = check_data_crc_first(); !s.ok()) return s;
    const std::string_view body(bytes_.data() + magic_n, n - 2 * magic_n);
    McapBytesIn in(body);
    bool first = true;
    while (in.remaining() > 0) {
      const size_t at = magic_n + in.position();
      uint8_t op = 0;
      uint64_t len = 0;
      std::string_view content;
      if (!in.u8(&op) || !in.u64(&len) || !in.raw(len, &content)) return fail("truncated record", at);
      if (first && static_cast<Opcode>(op) != Opcode::kHeader) return fail("the first record is not a Header", at);
      first = false;
      if (Status s = on_record(static_cast<Opcode>(op), content, at); !s.ok()) return s;
      if (footer_seen_) {
        if (in.remaining() != 0) return fail("bytes after the footer", magic_n + in.position());
        break;
      }
    }
    if (!footer_seen_) return fail("no footer", n);
    return std::move(records_);
  }

 private:
  Status fail(const std::string& what, size_t at) const {
    return Status::Error(name_ + ": " + what + " (at byte " + std::to_string(at) + ")");
  }

  Status on_record(Opcode op, std::string_view content, size_t at) {
    switch (op) {
      case Opcode::kChannel:
        return on_channel(content, at);
      case Opcode::kMessage:
        return on_message(content, at);
      case Opcode::kChunk:
        return on_chunk(content, at);
      case Opcode::kDataEnd:
        data_end_seen_ = true;
        return on_data_end(content, at);
      case Opcode::kFooter:
        return on_footer(content, at);
      case Opcode::kHeader:
        if (at != mcap::kMagicSize) return fail("a second Header", at);
        return Status::Ok();
      default:
        return Status::Ok();  // schemas, indexes, statistics, ...: not needed to read the records
    }
  }

  Status on_channel(std::string_view content, size_t at) {
    McapBytesIn in(content);
    uint16_t id = 0, schema_id = 0;
    std::string_view topic, encoding;
    if (!in.u16(&id) || !in.u16(&schema_id) || !in.str(&topic) || !in.str(&encoding))
      return fail("short Channel record", at);
    channels_[id] = ChannelInfo{record_kind_from_name(std::string(topic)), std::string(encoding)};
    return Status::Ok();
  }

  Status on_message(std::string_view content, size_t at) {
    McapBytesIn in(content);
    uint16_t channel = 0;
    uint32_t sequence = 0;
    uint64_t log_time = 0, publish_time = 0;
    if (!in.u16(&channel) || !in.u32(&sequence) || !in.u64(&log_time) || !in.u64(&publish_time)) {
      return fail("short Message record", at);
    }
    const auto it = channels_.find(channel);
    if (it == channels_.end())
      return fail("a message on channel " + std::to_string(channel) + ", which no Channel record defines", at);
    if (!it->second.kind) return Status::Ok();
    if (it->second.encoding != "json")
      return fail(
          "channel " + std::to_string(channel) + " has message encoding \"" + it->second.encoding + "\", not json", at);
    nlohmann::json body = nlohmann::json::parse(in.rest(), nullptr, false);
    if (body.is_discarded() || !body.is_object()) {
      return fail(std::string("a ") + record_kind_name(*it->second.kind) + " message whose data is not a JSON object",
                  at);
    }
    LogRecord r;
    r.kind = *it->second.kind;
    r.tick = tick_of_log_time_ns(log_time);
    r.body = std::move(body);
    records_.push_back(std::move(r));
    return Status::Ok();
  }

  Status on_chunk(std::string_view content, size_t at) {
    McapBytesIn in(content);
    uint64_t start_time = 0, end_time = 0, uncompressed_size = 0, stored_size = 0;
    uint32_t crc = 0;
    std::string_view compression, stored;
    if (!in.u64(&start_time) || !in.u64(&end_time) || !in.u64(&uncompressed_size) || !in.u32(&crc) ||
        !in.str(&compression) || !in.u64(&stored_size) || !in.raw(stored_size, &stored)) {
      return fail("short Chunk record", at);
    }
    if (uncompressed_size > kMaxChunkBytes)
      return fail("a chunk of " + std::to_string(uncompressed_size) + " bytes", at);
    std::string records;
    if (compression == "zstd") {
      auto z = zstd_decompress(stored, static_cast<size_t>(uncompressed_size));
      if (!z) return fail("chunk: " + z.status().message(), at);
      records = std::move(*z);
    } else if (compression.empty()) {
      if (stored.size() != uncompressed_size) return fail("an uncompressed chunk whose size is not its records'", at);
      records.assign(stored);
    } else {
      return fail("unknown chunk compression \"" + std::string(compression) + "\"", at);
    }
    if (crc != 0 && crc32_of(records.data(), records.size()) != crc) return fail("chunk CRC mismatch", at);
    McapBytesIn inner(records);
    while (inner.remaining() > 0) {
      uint8_t op = 0;
      uint64_t len = 0;
      std::string_view rec;
      if (!inner.u8(&op) || !inner.u64(&len) || !inner.raw(len, &rec)) return fail("truncated record in a chunk", at);
      switch (static_cast<Opcode>(op)) {
        case Opcode::kChannel:
          if (Status s = on_channel(rec, at); !s.ok()) return s;
          break;
        case Opcode::kMessage:
          if (Status s = on_message(rec, at); !s.ok()) return s;
          break;
        case Opcode::kSchema:
          break;
        default:
          return fail("record opcode " + std::to_string(op) + " inside a chunk", at);
      }
    }
    return Status::Ok();
  }

  // When the footer locates the DataEnd record (just before the summary),
  // its CRC is checked before anything in the data section is parsed, so
  // that no damaged length or size there is acted on. A file laid out
  // otherwise is checked as it is parsed (on_data_end).
  Status check_data_crc_first() {
    const size_t n = bytes_.size();
    const size_t footer_at = n - mcap::kMagicSize - mcap::kFooterRecordSize;
    McapBytesIn footer(std::string_view(bytes_).substr(footer_at, mcap::kFooterRecordSize));
    uint8_t op = 0;
    uint64_t len = 0, summary_start = 0;
    if (!footer.u8(&op) || !footer.u64(&len) || !footer.u64(&summary_start)) return Status::Ok();
    constexpr size_t kDataEndSize = mcap::kRecordPrefixSize + 4;
    if (static_cast<Opcode>(op) != Opcode::kFooter || len != mcap::kFooterContentSize ||
        summary_start < mcap::kMagicSize + kDataEndSize || summary_start > footer_at) {
      return Status::Ok();
    }
    const size_t data_end_at = summary_start - kDataEndSize;
    McapBytesIn data_end(std::string_view(bytes_).substr(data_end_at, kDataEndSize));
    uint32_t crc = 0;
    if (!data_end.u8(&op) || !data_end.u64(&len) || !data_end.u32(&crc) ||
        static_cast<Opcode>(op) != Opcode::kDataEnd || len != 4) {
      return Status::Ok();
    }
    if (crc != 0 && crc32_of(bytes_.data(), data_end_at) != crc) return fail("data section CRC mismatch", data_end_at);
    data_crc_checked_at_ = data_end_at;
    return Status::Ok();
  }

  Status on_data_end(std::string_view content, size_t at) {
    McapBytesIn in(content);
    uint32_t crc = 0;
    if (!in.u32(&crc)) return fail("short DataEnd record", at);
    if (at == data_crc_checked_at_) return Status::Ok();
    if (crc != 0 && crc32_of(bytes_.data(), at) != crc) return fail("data section CRC mismatch", at);
    return Status::Ok();
  }

  Status on_footer(std::string_view content, size_t at) {
    McapBytesIn in(content);
    uint64_t summary_start = 0, summary_offset_start = 0;
    uint32_t crc = 0;
    if (!in.u64(&summary_start) || !in.u64(&summary_offset_start) || !in.u32(&crc))
      return fail("short Footer record", at);
    footer_seen_ = true;
    if (!data_end_seen_) return fail("no DataEnd record before the footer", at);
    if (summary_start == 0 || crc == 0) return Status::Ok();
    if (summary_start > at) return fail("the footer's summary start is past the footer", at);
    const size_t covered_end = at + mcap::kRecordPrefixSize + 8 + 8;
    if (crc32_of(bytes_.data() + summary_start, covered_end - summary_start) != crc)
      return fail("summary CRC mismatch", at);
    return Status::Ok();
  }

  const std::string& bytes_;
  std::string name_;
  std::map<uint16_t, ChannelInfo> channels_;
  std::vector<LogRecord> records_;
  bool footer_seen_ = false;
  bool data_end_seen_ = false;
  size_t data_crc_checked_at_ = 0;  // the DataEnd whose CRC check_data_crc_first() verified; 0: none
};

}  // namespace

Expected<std::vector<LogRecord>> read_mcap_bytes(const std::string& bytes, const std::string& name) {
  return Parser(bytes, name).run();
}

Expected<std::vector<LogRecord>> read_mcap_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status::Error(path + ": cannot read");
  return read_mcap_bytes(text.str(), path);
}

}  // namespace legged::matchlog
