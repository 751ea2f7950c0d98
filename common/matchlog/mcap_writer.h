// The MCAP match log writer (MCAP specification, major version 0), the
// project's own:
//   magic, Header (profile "", library "legged-league"),
//   one Schema (encoding "jsonschema", record_schemas.h) and one Channel
//   (topic record_kind_name, message encoding "json") per record kind,
//   the Messages in Chunks of about `chunk_bytes` uncompressed records each
//   (zstd, or uncompressed), every chunk with its CRC and followed by one
//   MessageIndex per channel in it, DataEnd (the CRC of every byte before
//   it), the summary (Schemas, Channels, ChunkIndexes, Statistics), one
//   SummaryOffset per summary group, and the Footer with the summary CRC.
// Message log time and publish time: tick_log_time_ns(record.tick); the
// sequence counts the channel's messages from 0. kMeta is a message on the
// "meta" channel like the others.
//
// Memory: one chunk's records (and its compressed copy when it is flushed).
// Errors: a file that cannot be written; a record whose tick is lower than
// the one before.
#pragma once

#include <array>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "common/matchlog/log_writer.h"
#include "common/matchlog/mcap_format.h"

namespace legged::matchlog {

enum class ChunkCompression { kZstd, kNone };

struct McapWriterOptions {
  size_t chunk_bytes = 4u << 20;  // a chunk is flushed once its records reach this size
  ChunkCompression compression = ChunkCompression::kZstd;
  int zstd_level = 3;
};

class McapWriter : public LogWriter {
 public:
  static Expected<std::unique_ptr<LogWriter>> create(const std::string& path, McapWriterOptions options = {});
  ~McapWriter() override;

  Status write(const LogRecord& record) override;
  Status close() override;

 private:
  struct ChunkIndexEntry {
    uint64_t start_time = 0, end_time = 0, chunk_offset = 0, chunk_length = 0;
    std::vector<std::pair<uint16_t, uint64_t>> message_index_offsets;  // channel id, file offset
    uint64_t message_index_length = 0, compressed_size = 0, uncompressed_size = 0;
  };

  McapWriter(std::string path, McapWriterOptions options);
  Status start();
  Status flush_chunk();
  // Appends to the file; every byte before DataEnd enters the data CRC.
  Status emit(const std::string& bytes);
  // Every kind's Schema records, and its Channel records: in the data
  // section before the first message and again in the summary.
  static std::string schema_records();
  static std::string channel_records();

  std::string path_;
  McapWriterOptions o_;
  std::ofstream out_;
  Status error_;
  bool closed_ = false;
  uint64_t file_offset_ = 0;
  uint32_t data_crc_ = 0;
  int64_t last_tick_ = 0;

  // The open chunk.
  mcap::McapBytesOut chunk_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  std::array<std::vector<std::pair<uint64_t, uint64_t>>, kRecordKindCount> chunk_index_;  // log time, offset

  std::vector<ChunkIndexEntry> chunk_indexes_;
  std::array<uint32_t, kRecordKindCount> sequence_{};
  std::array<uint64_t, kRecordKindCount> message_counts_{};
  uint64_t message_count_ = 0, first_time_ = 0, last_time_ = 0;
};

}  // namespace legged::matchlog
