// The append-only journal: records come back exactly; a torn or corrupt
// tail ends the journal at the last whole record and is cut off on append.
#include "common/journal/journal.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/journal/byte_codec.h"

namespace legged::journal {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("legged-journal-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void truncate_to(const std::string& path, uint64_t size) { std::filesystem::resize_file(path, size); }

TEST(Journal, RecordsComeBackInOrderWithTheirTypes) {
  const std::string path = temp_path("order.jrnl");
  {
    auto w = Writer::create(path);
    ASSERT_TRUE(w.ok()) << w.status().message();
    (*w)->append(1, std::string("first"));
    (*w)->append(7, std::string("\0second\xff", 8));
    (*w)->append(2, std::string());
    ASSERT_TRUE((*w)->flush().ok());
  }
  auto c = read(path);
  ASSERT_TRUE(c.ok()) << c.status().message();
  ASSERT_EQ(c->records.size(), 3u);
  EXPECT_EQ(c->records[0].type, 1);
  EXPECT_EQ(c->records[0].payload, "first");
  EXPECT_EQ(c->records[1].type, 7);
  EXPECT_EQ(c->records[1].payload, std::string("\0second\xff", 8));
  EXPECT_EQ(c->records[2].payload, "");
  EXPECT_FALSE(c->torn_tail);
  EXPECT_EQ(c->valid_bytes, std::filesystem::file_size(path));
}

TEST(Journal, OnlyFlushedRecordsReachTheFile) {
  const std::string path = temp_path("flush.jrnl");
  auto w = Writer::create(path);
  ASSERT_TRUE(w.ok());
  (*w)->append(1, std::string("kept"));
  ASSERT_TRUE((*w)->flush().ok());
  (*w)->append(1, std::string("buffered"));
  auto c = read(path);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->records.size(), 1u);
  EXPECT_EQ(c->records[0].payload, "kept");
}

TEST(Journal, ATornLastRecordEndsTheJournalAndIsCutOffOnAppend) {
  const std::string path = temp_path("torn.jrnl");
  uint64_t after_two = 0;
  {
    auto w = Writer::create(path);
    (*w)->append(1, std::string("one"));
    (*w)->append(1, std::string("two"));
    ASSERT_TRUE((*w)->flush().ok());
    after_two = (*w)->bytes_written();
    (*w)->append(1, std::string("three, torn by a crash"));
  }
  // Every cut inside the third record leaves the first two.
  const uint64_t full = std::filesystem::file_size(path);
  for (uint64_t size = after_two + 1; size < full; ++size) {
    truncate_to(path, size);
    auto c = read(path);
    ASSERT_TRUE(c.ok());
    ASSERT_EQ(c->records.size(), 2u) << "cut at " << size;
    EXPECT_TRUE(c->torn_tail);
    EXPECT_EQ(c->valid_bytes, after_two);
  }
  auto c = read(path);
  auto w = Writer::open_for_append(path, *c);
  ASSERT_TRUE(w.ok()) << w.status().message();
  (*w)->append(3, std::string("after recovery"));
  ASSERT_TRUE((*w)->flush().ok());
  auto again = read(path);
  ASSERT_EQ(again->records.size(), 3u);
  EXPECT_EQ(again->records[2].type, 3);
  EXPECT_EQ(again->records[2].payload, "after recovery");
  EXPECT_FALSE(again->torn_tail);
}

TEST(Journal, ACorruptByteEndsTheJournalAtTheRecordBeforeIt) {
  const std::string path = temp_path("corrupt.jrnl");
  {
    auto w = Writer::create(path);
    (*w)->append(1, std::string("one"));
    (*w)->append(1, std::string("two"));
    (*w)->append(1, std::string("three"));
  }
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  // Byte 0 of the second record's payload: 8 magic + (9 + 3) + 9.
  f.seekp(8 + 12 + 9);
  f.put('X');
  f.close();
  auto c = read(path);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->records.size(), 1u);
  EXPECT_TRUE(c->torn_tail);
}

TEST(Journal, AFileThatIsNoJournalIsAnError) {
  const std::string path = temp_path("not.jrnl");
  std::ofstream(path) << "hello";
  auto c = read(path);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("not a legged journal"), std::string::npos);
  EXPECT_FALSE(read(temp_path("missing.jrnl")).ok());
}

TEST(Journal, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32(0, "123456789", 9), 0xCBF43926u);
  // Chained over two parts it equals the CRC of the whole.
  EXPECT_EQ(crc32(crc32(0, "1234", 4), "56789", 5), 0xCBF43926u);
}

TEST(ByteCodec, ValuesRoundTripBitForBit) {
  ByteWriter w;
  w.put<int32_t>(-5);
  w.put<double>(-0.1);
  w.put<float>(3.25f);
  w.put<uint64_t>(0xFFFFFFFFFFFFFFFFull);
  w.put_string("hello");
  ByteReader r(w.bytes());
  EXPECT_EQ(r.get<int32_t>(), -5);
  EXPECT_EQ(r.get<double>(), -0.1);
  EXPECT_EQ(r.get<float>(), 3.25f);
  EXPECT_EQ(r.get<uint64_t>(), 0xFFFFFFFFFFFFFFFFull);
  EXPECT_EQ(r.get_string(), "hello");
  EXPECT_TRUE(r.at_end());
  EXPECT_FALSE(r.failed());
}

TEST(ByteCodec, ReadingPastTheEndFailsInsteadOfOverrunning) {
  ByteWriter w;
  w.put<uint32_t>(1000);  // a string length with no bytes behind it
  ByteReader r(w.bytes());
  EXPECT_EQ(r.get_string(), "");
  EXPECT_TRUE(r.failed());
  ByteReader short_read(std::string_view("ab"));
  EXPECT_EQ(short_read.get<uint64_t>(), 0u);
  EXPECT_TRUE(short_read.failed());
}

}  // namespace
}  // namespace legged::journal
