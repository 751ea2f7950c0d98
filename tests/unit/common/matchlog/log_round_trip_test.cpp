// Both log formats give back what was written: every record, in order,
// with its kind, its tick and its body; the file name chooses the format.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/matchlog/jsonl_log.h"
#include "common/matchlog/log_reader.h"
#include "common/matchlog/log_writer.h"
#include "common/matchlog/mcap_reader.h"
#include "common/matchlog/mcap_writer.h"
#include "tests/unit/common/matchlog/matchlog_test_records.h"

namespace legged::matchlog {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "legged_matchlog_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void write_all(LogWriter& w, const std::vector<LogRecord>& records) {
  for (const LogRecord& r : records) ASSERT_TRUE(w.write(r).ok());
  ASSERT_TRUE(w.close().ok());
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_same(const std::vector<LogRecord>& want, const std::vector<LogRecord>& got, bool ticks_from_bodies) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << "record " << i;
    int64_t tick = want[i].tick;
    if (ticks_from_bodies && want[i].kind == RecordKind::kRobotStatus) tick = want[i].body["tick"].get<int64_t>();
    EXPECT_EQ(got[i].tick, tick) << "record " << i;
    EXPECT_EQ(got[i].body, want[i].body) << "record " << i;
  }
}

TEST(LogRecord, KindNamesRoundTripAndUnknownNamesAreRefused) {
  for (RecordKind k : kAllRecordKinds) EXPECT_EQ(record_kind_from_name(record_kind_name(k)), k);
  EXPECT_STREQ(record_kind_name(RecordKind::kGameState), "game_state");
  EXPECT_STREQ(record_kind_name(RecordKind::kRobotStatus), "robot_status");
  EXPECT_FALSE(record_kind_from_name("Truth").has_value());
  EXPECT_EQ(tick_log_time_ns(25), 1'000'000'000u);
  EXPECT_EQ(tick_of_log_time_ns(tick_log_time_ns(30000)), 30000);
}

TEST(McapLog, ZstdChunksGiveBackEveryRecordInOrder) {
  const auto records = test::sample_log(400);
  const std::string path = temp_path("zstd.mcap");
  McapWriterOptions o;
  o.chunk_bytes = 16 * 1024;  // many chunks
  auto w = McapWriter::create(path, o);
  ASSERT_TRUE(w.ok()) << w.status().message();
  write_all(**w, records);
  auto got = read_mcap_log(path);
  ASSERT_TRUE(got.ok()) << got.status().message();
  expect_same(records, *got, false);
}

TEST(McapLog, UncompressedChunksGiveBackEveryRecordInOrder) {
  const auto records = test::sample_log(120);
  const std::string path = temp_path("plain.mcap");
  McapWriterOptions o;
  o.chunk_bytes = 8 * 1024;
  o.compression = ChunkCompression::kNone;
  auto w = McapWriter::create(path, o);
  ASSERT_TRUE(w.ok());
  write_all(**w, records);
  auto got = read_log(path);
  ASSERT_TRUE(got.ok()) << got.status().message();
  expect_same(records, *got, false);
}

TEST(McapLog, ZstdMakesTheLogSeveralTimesSmallerThanJsonLines) {
  const auto records = test::sample_log(1000);
  auto m = open_log_writer(temp_path("size.mcap"));
  auto j = open_log_writer(temp_path("size.jsonl"));
  ASSERT_TRUE(m.ok() && j.ok());
  write_all(**m, records);
  write_all(**j, records);
  const auto mcap_bytes = std::filesystem::file_size(temp_path("size.mcap"));
  const auto jsonl_bytes = std::filesystem::file_size(temp_path("size.jsonl"));
  EXPECT_LT(mcap_bytes * 4, jsonl_bytes) << mcap_bytes << " vs " << jsonl_bytes;
}

TEST(McapLog, AnEmptyLogIsAValidFileWithNoRecords) {
  const std::string path = temp_path("empty.mcap");
  auto w = open_log_writer(path);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE((*w)->close().ok());
  auto got = read_log(path);
  ASSERT_TRUE(got.ok()) << got.status().message();
  EXPECT_TRUE(got->empty());
}

TEST(McapLog, ARecordOfAnEarlierTickIsRefused) {
  auto w = open_log_writer(temp_path("backwards.mcap"));
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE((*w)->write(test::make_record(RecordKind::kTruth, 5, {{"tick", 5}})).ok());
  const Status s = (*w)->write(test::make_record(RecordKind::kTruth, 4, {{"tick", 4}}));
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("tick 4 after tick 5"), std::string::npos) << s.message();
}

TEST(McapLog, TheFileStartsAndEndsWithTheMagicAndNamesTheLibrary) {
  const std::string path = temp_path("magic.mcap");
  auto w = open_log_writer(path);
  ASSERT_TRUE(w.ok());
  write_all(**w, test::sample_log(3));
  const std::string bytes = read_bytes(path);
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(bytes.size(), 16u);
  EXPECT_EQ(bytes.substr(0, 8), magic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), magic);
  EXPECT_EQ(bytes[8], '\x01');  // the Header record
  EXPECT_NE(bytes.find("legged-league"), std::string::npos);
}

TEST(JsonLinesLog, GivesBackEveryRecordWithItsBodysTick) {
  const auto records = test::sample_log(120);
  const std::string path = temp_path("log.jsonl");
  auto w = open_log_writer(path);
  ASSERT_TRUE(w.ok());
  write_all(**w, records);
  auto got = read_log(path);
  ASSERT_TRUE(got.ok()) << got.status().message();
  expect_same(records, *got, true);
}

TEST(JsonLinesLog, ALineIsTheBodyWithItsKind) {
  const std::string path = temp_path("line.jsonl");
  auto w = open_log_writer(path);
  ASSERT_TRUE(w.ok());
  write_all(**w, {test::make_record(RecordKind::kEvent, 3,
                                    {{"tick", 3}, {"type", "goal"}, {"detail", "d"}, {"robots", {1}}})});
  EXPECT_EQ(read_bytes(path), "{\"detail\":\"d\",\"kind\":\"event\",\"robots\":[1],\"tick\":3,\"type\":\"goal\"}\n");
}

TEST(JsonLinesLog, ABadLineIsAnErrorNamingIt) {
  const std::string path = temp_path("bad.jsonl");
  std::ofstream(path) << "{\"kind\":\"truth\",\"tick\":0}\n{\"kind\":\"truth\",\"tick\":\n";
  auto got = read_log(path);
  ASSERT_FALSE(got.ok());
  EXPECT_NE(got.status().message().find("line 2"), std::string::npos) << got.status().message();
  std::ofstream(path) << "{\"kind\":\"pose\",\"tick\":0}\n";
  got = read_log(path);
  ASSERT_FALSE(got.ok());
  EXPECT_NE(got.status().message().find("unknown kind \"pose\""), std::string::npos) << got.status().message();
}

TEST(LogFormat, TheExtensionChoosesTheFormatAndAnyOtherIsAnError) {
  EXPECT_EQ(*log_format_of("a/b/match.mcap"), LogFormat::kMcap);
  EXPECT_EQ(*log_format_of("match.jsonl"), LogFormat::kJsonLines);
  for (const std::string bad : {"match.json", "match", "match.MCAP", "mcap"}) {
    auto f = log_format_of(bad);
    ASSERT_FALSE(f.ok()) << bad;
    EXPECT_EQ(f.status().message(), "--log: " + bad + ": unknown log format (use .mcap or .jsonl)");
    EXPECT_FALSE(open_log_writer(temp_path(bad)).ok());
    EXPECT_FALSE(read_log(bad).ok());
  }
}

TEST(LogFormat, AnUnwritablePathIsAnError) {
  auto w = open_log_writer("/proc/no/such/dir/log.mcap");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.status().message().find("cannot write"), std::string::npos);
}

}  // namespace
}  // namespace legged::matchlog
