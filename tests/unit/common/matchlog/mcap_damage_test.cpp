// A damaged MCAP log is an error, never a crash and never wrong records:
// bad magic, every truncation, every flipped byte, a chunk CRC, an unknown
// compression, a file that is not MCAP at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/matchlog/crc32.h"
#include "common/matchlog/mcap_reader.h"
#include "common/matchlog/mcap_writer.h"
#include "tests/unit/common/matchlog/matchlog_test_records.h"

namespace legged::matchlog {
namespace {

std::string written_log(int ticks, McapWriterOptions o = {}) {
  const auto dir = std::filesystem::temp_directory_path() / "legged_matchlog_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / ("damage_" + std::to_string(ticks) + ".mcap")).string();
  auto w = McapWriter::create(path, o);
  EXPECT_TRUE(w.ok());
  for (const LogRecord& r : test::sample_log(ticks)) EXPECT_TRUE((*w)->write(r).ok());
  EXPECT_TRUE((*w)->close().ok());
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The DataEnd's CRC set to 0 ("not available"), as a writer that does not
// compute it leaves it: damage inside the data section then reaches the
// chunk checks. DataEnd sits just before the summary the footer points to.
void drop_data_crc(std::string& bytes) {
  const size_t footer_at = bytes.size() - 8 - 29;
  uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i) {
    summary_start |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[footer_at + 9 + i])) << (8 * i);
  }
  const size_t crc_at = summary_start - 4;
  ASSERT_EQ(bytes[crc_at - 9], '\x0F') << "no DataEnd before the summary";
  for (int i = 0; i < 4; ++i) bytes[crc_at + i] = '\0';
}

std::string error_of(const std::string& bytes) {
  auto r = read_mcap_bytes(bytes, "log.mcap");
  return r.ok() ? std::string() : r.status().message();
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32_of("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32_update(crc32_of("1234", 4), "56789", 5), 0xCBF43926u);
  EXPECT_EQ(crc32_of("", 0), 0u);
}

TEST(McapDamage, TheUndamagedLogReads) { EXPECT_EQ(error_of(written_log(20)), ""); }

TEST(McapDamage, BadMagicIsAnError) {
  std::string bytes = written_log(5);
  bytes[1] = 'X';
  EXPECT_NE(error_of(bytes).find("not an MCAP file (bad magic)"), std::string::npos) << error_of(bytes);
  EXPECT_NE(error_of("{\"kind\":\"truth\"}\n").find("bad magic"), std::string::npos);
  EXPECT_NE(error_of("").find("truncated"), std::string::npos) << error_of("");
}

TEST(McapDamage, EveryTruncationIsAnError) {
  const std::string bytes = written_log(10);
  for (size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_NE(error_of(bytes.substr(0, n)), "") << "truncated to " << n << " bytes";
  }
  EXPECT_NE(error_of(bytes.substr(0, bytes.size() / 2)).find("truncated"), std::string::npos);
}

TEST(McapDamage, EveryFlippedByteIsAnError) {
  McapWriterOptions o;
  o.chunk_bytes = 1024;  // several chunks and message indexes
  const std::string bytes = written_log(4, o);
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::string damaged = bytes;
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5A);
    ASSERT_NE(error_of(damaged), "") << "byte " << i << " of " << bytes.size() << " flipped";
  }
}

TEST(McapDamage, AChangedChunkIsACrcMismatch) {
  McapWriterOptions o;
  o.compression = ChunkCompression::kNone;
  std::string bytes = written_log(5, o);
  const size_t at = bytes.find("\"chase_ball\"");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 1] = 'C';
  EXPECT_NE(error_of(bytes).find("data section CRC mismatch"), std::string::npos) << error_of(bytes);
  drop_data_crc(bytes);
  EXPECT_NE(error_of(bytes).find("chunk CRC mismatch"), std::string::npos) << error_of(bytes);
}

TEST(McapDamage, AnUnknownCompressionIsNamed) {
  std::string bytes = written_log(5);
  const size_t at = bytes.find("zstd");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 4, "lz4x");
  drop_data_crc(bytes);
  EXPECT_NE(error_of(bytes).find("unknown chunk compression \"lz4x\""), std::string::npos) << error_of(bytes);
}

TEST(McapDamage, ADamagedSummaryIsACrcMismatch) {
  std::string bytes = written_log(5);
  // The last Statistics byte sits just before the summary offsets; any
  // byte between the data end and the footer CRC is covered.
  const size_t footer_crc_at = bytes.size() - 8 - 4;
  bytes[footer_crc_at - 40] ^= 0x01;
  EXPECT_NE(error_of(bytes), "");
}

TEST(McapDamage, AMissingFileIsAnError) {
  auto r = read_mcap_log("/proc/no/such/file.mcap");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace legged::matchlog
