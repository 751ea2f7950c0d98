#include "common/matchlog/mcap_writer.h"

#include <utility>

#include "common/matchlog/crc32.h"
#include "common/matchlog/record_schemas.h"
#include "common/matchlog/zstd_codec.h"

namespace legged::matchlog {

using mcap::McapBytesOut;
using mcap::Opcode;

namespace {

constexpr const char* kLibrary = "legged-league";

uint16_t channel_id(RecordKind kind) { return static_cast<uint16_t>(static_cast<int>(kind) + 1); }
size_t kind_index(RecordKind kind) { return static_cast<size_t>(kind); }

}  // namespace

McapWriter::McapWriter(std::string path, McapWriterOptions options) : path_(std::move(path)), o_(options) {}

McapWriter::~McapWriter() {
  if (!closed_) close();
}

Expected<std::unique_ptr<LogWriter>> McapWriter::create(const std::string& path, McapWriterOptions options) {
  std::unique_ptr<McapWriter> w(new McapWriter(path, options));
  w->out_.open(path, std::ios::binary | std::ios::trunc);
  if (!w->out_) return Status::Error("--log: cannot write " + path);
  if (Status s = w->start(); !s.ok()) return s;
  return std::unique_ptr<LogWriter>(std::move(w));
}

Status McapWriter::emit(const std::string& bytes) {
  if (!error_.ok()) return error_;
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) {
    error_ = Status::Error("--log: cannot write " + path_);
    return error_;
  }
  data_crc_ = crc32_update(data_crc_, bytes.data(), bytes.size());
  file_offset_ += bytes.size();
  return Status::Ok();
}

std::string McapWriter::schema_records() {
  McapBytesOut out;
  for (RecordKind kind : kAllRecordKinds) {
    McapBytesOut schema;
    schema.u16(channel_id(kind));
    schema.str(record_schema_name(kind));
    schema.str("jsonschema");
    schema.str(record_schema(kind).dump());
    out.record(Opcode::kSchema, schema.bytes());
  }
  return out.bytes();
}

std::string McapWriter::channel_records() {
  McapBytesOut out;
  for (RecordKind kind : kAllRecordKinds) {
    McapBytesOut channel;
    channel.u16(channel_id(kind));
    channel.u16(channel_id(kind));  // its schema
    channel.str(record_kind_name(kind));
    channel.str("json");
    channel.u32(0);  // no metadata
    out.record(Opcode::kChannel, channel.bytes());
  }
  return out.bytes();
}

Status McapWriter::start() {
  McapBytesOut head;
  head.raw(std::string_view(mcap::kMagic, mcap::kMagicSize));
  McapBytesOut header;
  header.str("");  // profile: none
  header.str(kLibrary);
  head.record(Opcode::kHeader, header.bytes());
  head.raw(schema_records());
  head.raw(channel_records());
  return emit(head.bytes());
}

Status McapWriter::write(const LogRecord& record) {
  if (closed_) return Status::Error("--log: " + path_ + ": written after close");
  if (!error_.ok()) return error_;
  if (record.tick < last_tick_) {
    return Status::Error("--log: " + path_ + ": a " + record_kind_name(record.kind) + " record of tick " +
                         std::to_string(record.tick) + " after tick " + std::to_string(last_tick_));
  }
  last_tick_ = record.tick;
  const uint64_t time_ns = tick_log_time_ns(record.tick);
  const size_t k = kind_index(record.kind);
  McapBytesOut message;
  message.u16(channel_id(record.kind));
  message.u32(sequence_[k]++);
  message.u64(time_ns);  // log time
  message.u64(time_ns);  // publish time
  message.raw(record.body.dump());
  if (chunk_.size() == 0) chunk_start_time_ = time_ns;
  chunk_end_time_ = time_ns;
  chunk_index_[k].emplace_back(time_ns, chunk_.size());
  chunk_.record(Opcode::kMessage, message.bytes());
  if (message_count_ == 0) first_time_ = time_ns;
  last_time_ = time_ns;
  ++message_count_;
  ++message_counts_[k];
  if (chunk_.size() >= o_.chunk_bytes) return flush_chunk();
  return Status::Ok();
}

Status McapWriter::flush_chunk() {
  if (chunk_.size() == 0) return error_;
  const std::string& records = chunk_.bytes();
  std::string stored;
  const char* compression = "";
  if (o_.compression == ChunkCompression::kZstd) {
    auto z = zstd_compress(records, o_.zstd_level);
    if (!z) {
      error_ = Status::Error("--log: " + path_ + ": " + z.status().message());
      return error_;
    }
    stored = std::move(*z);
    compression = "zstd";
  } else {
    stored = records;
  }
  ChunkIndexEntry entry;
  entry.start_time = chunk_start_time_;
  entry.end_time = chunk_end_time_;
  entry.uncompressed_size = records.size();
  entry.compressed_size = stored.size();
  McapBytesOut chunk;
  chunk.u64(chunk_start_time_);
  chunk.u64(chunk_end_time_);
  chunk.u64(records.size());
  chunk.u32(crc32_of(records.data(), records.size()));
  chunk.str(compression);
  chunk.u64(stored.size());
  chunk.raw(stored);
  McapBytesOut chunk_record;
  chunk_record.record(Opcode::kChunk, chunk.bytes());
  entry.chunk_offset = file_offset_;
  entry.chunk_length = chunk_record.size();
  if (Status s = emit(chunk_record.bytes()); !s.ok()) return s;

  McapBytesOut indexes;
  for (RecordKind kind : kAllRecordKinds) {
    const auto& entries = chunk_index_[kind_index(kind)];
    if (entries.empty()) continue;
    entry.message_index_offsets.emplace_back(channel_id(kind), file_offset_ + indexes.size());
    McapBytesOut index;
    index.u16(channel_id(kind));
    index.u32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time_ns, offset] : entries) {
      index.u64(time_ns);
      index.u64(offset);
    }
    indexes.record(Opcode::kMessageIndex, index.bytes());
  }
  entry.message_index_length = indexes.size();
  if (Status s = emit(indexes.bytes()); !s.ok()) return s;
  chunk_indexes_.push_back(std::move(entry));
  chunk_.clear();
  for (auto& e : chunk_index_) e.clear();
  return Status::Ok();
}

Status McapWriter::close() {
  if (closed_) return error_;
  closed_ = true;
  if (Status s = flush_chunk(); !s.ok()) return s;

  McapBytesOut data_end;
  data_end.u32(data_crc_);
  McapBytesOut data_end_record;
  data_end_record.record(Opcode::kDataEnd, data_end.bytes());
  if (Status s = emit(data_end_record.bytes()); !s.ok()) return s;

  // The summary, one group per record type, then where each group starts.
  const uint64_t summary_start = file_offset_;
  McapBytesOut summary;
  struct Group {
    Opcode op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, const std::string& records) {
    if (records.empty()) return;
    groups.push_back({op, summary_start + summary.size(), records.size()});
    summary.raw(records);
  };
  group(Opcode::kSchema, schema_records());
  group(Opcode::kChannel, channel_records());
  McapBytesOut chunk_indexes;
  for (const ChunkIndexEntry& e : chunk_indexes_) {
    McapBytesOut c;
    c.u64(e.start_time);
    c.u64(e.end_time);
    c.u64(e.chunk_offset);
    c.u64(e.chunk_length);
    c.u32(static_cast<uint32_t>(e.message_index_offsets.size() * 10));
    for (const auto& [id, offset] : e.message_index_offsets) {
      c.u16(id);
      c.u64(offset);
    }
    c.u64(e.message_index_length);
    c.str(o_.compression == ChunkCompression::kZstd ? "zstd" : "");
    c.u64(e.compressed_size);
    c.u64(e.uncompressed_size);
    chunk_indexes.record(Opcode::kChunkIndex, c.bytes());
  }
  group(Opcode::kChunkIndex, chunk_indexes.bytes());
  McapBytesOut stats;
  stats.u64(message_count_);
  stats.u16(static_cast<uint16_t>(kRecordKindCount));  // schemas
  stats.u32(static_cast<uint32_t>(kRecordKindCount));  // channels
  stats.u32(0);                                        // attachments
  stats.u32(0);                                        // metadata
  stats.u32(static_cast<uint32_t>(chunk_indexes_.size()));
  stats.u64(first_time_);
  stats.u64(last_time_);
  stats.u32(static_cast<uint32_t>(kRecordKindCount * 10));
  for (RecordKind kind : kAllRecordKinds) {
    stats.u16(channel_id(kind));
    stats.u64(message_counts_[kind_index(kind)]);
  }
  McapBytesOut stats_record;
  stats_record.record(Opcode::kStatistics, stats.bytes());
  group(Opcode::kStatistics, stats_record.bytes());

  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    McapBytesOut offset;
    offset.u8(static_cast<uint8_t>(g.op));
    offset.u64(g.start);
    offset.u64(g.length);
    summary.record(Opcode::kSummaryOffset, offset.bytes());
  }
  // The footer's CRC covers the summary, the summary offsets and the footer
  // up to the CRC itself.
  McapBytesOut footer;
  footer.u8(static_cast<uint8_t>(Opcode::kFooter));
  footer.u64(mcap::kFooterContentSize);
  footer.u64(summary_start);
  footer.u64(summary_offset_start);
  uint32_t summary_crc = crc32_of(summary.bytes().data(), summary.size());
  summary_crc = crc32_update(summary_crc, footer.bytes().data(), footer.size());
  footer.u32(summary_crc);
  footer.raw(std::string_view(mcap::kMagic, mcap::kMagicSize));
  summary.raw(footer.bytes());
  if (Status s = emit(summary.bytes()); !s.ok()) return s;
  out_.close();
  if (out_.fail()) error_ = Status::Error("--log: cannot write " + path_);
  return error_;
}

}  // namespace legged::matchlog
