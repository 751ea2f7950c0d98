// Writes the logs the reference-reader test (tests/node/mcap) checks:
//   OUT/zstd.mcap       zstd chunks of 64 KiB (several chunks)
//   OUT/plain.mcap      uncompressed chunks of 32 KiB
//   OUT/expected.jsonl  what both hold: one {"kind","tick","body"} per record
// Usage: matchlog_write_fixture_logs OUT_DIR. Exit 1 when a file cannot be
// written.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/matchlog/mcap_writer.h"
#include "tests/unit/common/matchlog/matchlog_test_records.h"

namespace {

using legged::matchlog::ChunkCompression;
using legged::matchlog::McapWriter;
using legged::matchlog::McapWriterOptions;

bool write_mcap(const std::string& path, const std::vector<legged::matchlog::LogRecord>& records, McapWriterOptions o) {
  auto w = McapWriter::create(path, o);
  if (!w) {
    std::fprintf(stderr, "error: %s\n", w.status().message().c_str());
    return false;
  }
  for (const auto& r : records) {
    if (auto s = (*w)->write(r); !s.ok()) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return false;
    }
  }
  const auto s = (*w)->close();
  if (!s.ok()) std::fprintf(stderr, "error: %s\n", s.message().c_str());
  return s.ok();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  const auto records = legged::matchlog::test::sample_log(1500);
  McapWriterOptions zstd;
  zstd.chunk_bytes = 64 * 1024;
  McapWriterOptions plain;
  plain.chunk_bytes = 32 * 1024;
  plain.compression = ChunkCompression::kNone;
  if (!write_mcap(dir + "/zstd.mcap", records, zstd) || !write_mcap(dir + "/plain.mcap", records, plain)) return 1;
  std::ofstream expected(dir + "/expected.jsonl");
  for (const auto& r : records) {
    expected << nlohmann::json{{"kind", record_kind_name(r.kind)}, {"tick", r.tick}, {"body", r.body}}.dump() << '\n';
  }
  return expected ? 0 : 1;
}
