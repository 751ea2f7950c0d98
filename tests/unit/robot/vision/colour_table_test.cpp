// The colour table: planes, look-up, and the file format's refusals.
#include "robot/vision/colour_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "common/core/rng.h"
#include "robot/vision/crc32.h"

namespace legged::robot::vision {
namespace {

// Unique per test and process: ctest runs the discovered tests in parallel.
std::string temp_path(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "legged_vision_" + info->test_suite_name() + "_" + info->name() + "_" +
         std::to_string(::getpid()) + "_" + name;
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A table with a seeded scatter of trained cells in every plane.
ColourTable trained_table(const std::vector<int>& boundaries, uint64_t seed) {
  ColourTable t = *ColourTable::create(boundaries);
  RngStream rng(seed, 1);
  for (int p = 0; p < t.plane_count(); ++p) {
    for (int k = 0; k < 500; ++k) {
      t.set(p, static_cast<uint8_t>(rng.below(256)), static_cast<uint8_t>(rng.below(256)),
            static_cast<ColourClass>(rng.below(kColourClassCount)));
    }
  }
  return t;
}

void rewrite_crc(std::vector<uint8_t>& bytes) {
  const uint32_t c = crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<uint8_t>(c >> (8 * i));
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0xCBF43926u);
  const auto* p = reinterpret_cast<const uint8_t*>(s.data());
  EXPECT_EQ(crc32(p + 4, 5, crc32(p, 4)), 0xCBF43926u);  // in pieces
}

TEST(ColourTable, DefaultHasFourteenUnequalPlanesDenserAtLowY) {
  const ColourTable t;
  ASSERT_EQ(t.plane_count(), 14);
  const std::vector<int>& b = t.plane_boundaries();
  EXPECT_EQ(b, (std::vector<int>{0, 16, 24, 32, 40, 48, 56, 64, 80, 96, 112, 144, 176, 208, 256}));
  int planes_below_64 = 0, planes_above_128 = 0, min_width = 256, max_width = 0;
  for (int i = 0; i < t.plane_count(); ++i) {
    if (b[i + 1] <= 64) ++planes_below_64;
    if (b[i] >= 128) ++planes_above_128;
    min_width = std::min(min_width, b[i + 1] - b[i]);
    max_width = std::max(max_width, b[i + 1] - b[i]);
  }
  EXPECT_LT(min_width, max_width);               // unequal
  EXPECT_GT(planes_below_64, planes_above_128);  // the darkest quarter has more planes than the brightest half
  EXPECT_EQ(planes_below_64, 7);
  // The widest plane is the brightest, a narrowest one is dark.
  EXPECT_EQ(b[14] - b[13], max_width);
  EXPECT_EQ(b[2] - b[1], min_width);
}

TEST(ColourTable, EveryYMapsToThePlaneContainingIt) {
  const ColourTable t;
  const std::vector<int>& b = t.plane_boundaries();
  for (int y = 0; y < 256; ++y) {
    const int p = t.plane_of(static_cast<uint8_t>(y));
    ASSERT_LE(b[p], y);
    ASSERT_LT(y, b[p + 1]);
  }
  EXPECT_EQ(t.plane_of(15), 0);
  EXPECT_EQ(t.plane_of(16), 1);
  EXPECT_EQ(t.plane_of(255), 13);
}

TEST(ColourTable, ClassifyUsesTheYPlane) {
  ColourTable t;
  // The same chroma is orange when bright and robot red when dark.
  t.set(t.plane_of(150), 100, 180, ColourClass::kOrange);
  t.set(t.plane_of(20), 100, 180, ColourClass::kRobotRed);
  EXPECT_EQ(t.classify(150, 100, 180), ColourClass::kOrange);
  EXPECT_EQ(t.classify(170, 100, 180), ColourClass::kOrange);  // same plane [144, 176)
  EXPECT_EQ(t.classify(20, 100, 180), ColourClass::kRobotRed);
  EXPECT_EQ(t.classify(26, 100, 180), ColourClass::kUnclassified);   // next plane [24, 32)
  EXPECT_EQ(t.classify(150, 100, 181), ColourClass::kUnclassified);  // untrained cell
}

TEST(ColourTable, FillSetsAnInclusiveRectangle) {
  ColourTable t;
  t.fill(3, 10, 12, 20, 21, ColourClass::kPink);
  int pink = 0;
  for (int u = 0; u < 256; ++u) {
    for (int v = 0; v < 256; ++v)
      pink += t.at(3, static_cast<uint8_t>(u), static_cast<uint8_t>(v)) == ColourClass::kPink;
  }
  EXPECT_EQ(pink, 6);
  EXPECT_EQ(t.at(3, 12, 21), ColourClass::kPink);
  EXPECT_EQ(t.at(4, 12, 21), ColourClass::kUnclassified);
}

TEST(ColourTable, CreateRefusesBadBoundaries) {
  EXPECT_TRUE(ColourTable::create({0, 256}).ok());
  EXPECT_NE(ColourTable::create({0, 128}).status().message().find("end at 256"), std::string::npos);
  EXPECT_NE(ColourTable::create({1, 256}).status().message().find("start at 0"), std::string::npos);
  EXPECT_NE(ColourTable::create({0, 64, 64, 256}).status().message().find("strictly increasing"), std::string::npos);
  EXPECT_FALSE(ColourTable::create({0}).ok());
  std::vector<int> too_many;
  for (int y = 0; y <= 256; y += 2) too_many.push_back(y);  // 128 planes
  EXPECT_FALSE(ColourTable::create(too_many).ok());
}

TEST(ColourTableFile, SaveLoadRoundTripIsEqual) {
  for (const auto& bounds :
       {ColourTable::default_plane_boundaries(), std::vector<int>{0, 100, 256}, std::vector<int>{0, 256}}) {
    const ColourTable t = trained_table(bounds, bounds.size());
    const std::string path = temp_path("roundtrip.lct");
    ASSERT_TRUE(t.save(path).ok());
    const Expected<ColourTable> back = ColourTable::load(path);
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->plane_boundaries(), bounds);
    EXPECT_TRUE(*back == t);
    EXPECT_EQ(back->serialise(), t.serialise());
    std::remove(path.c_str());
  }
}

class ColourTableFileRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(trained_table(ColourTable::default_plane_boundaries(), 9).save(path_).ok());
    bytes_ = read_bytes(path_);
    ASSERT_GT(bytes_.size(), 14u * 65536u);
  }
  void TearDown() override { std::remove(path_.c_str()); }
  // Writes `bytes` over the file and returns load()'s error message.
  std::string refusal(const std::vector<uint8_t>& bytes) {
    write_bytes(path_, bytes);
    const Expected<ColourTable> t = ColourTable::load(path_);
    return t.ok() ? "(loaded)" : t.status().message();
  }
  const std::string path_ = temp_path("colours.lct");
  std::vector<uint8_t> bytes_;
};

TEST_F(ColourTableFileRefusal, TruncatedFile) {
  std::vector<uint8_t> cut(bytes_.begin(), bytes_.end() - 1000);
  EXPECT_EQ(refusal(cut),
            path_ + ": truncated (" + std::to_string(cut.size()) + " of " + std::to_string(bytes_.size()) + " bytes)");
  cut.resize(12);  // inside the header
  EXPECT_EQ(refusal(cut), path_ + ": truncated (12 bytes, shorter than the header)");
}

TEST_F(ColourTableFileRefusal, FlippedByteIsAChecksumMismatch) {
  for (size_t at : {bytes_.size() / 2, size_t{30}, bytes_.size() - 1}) {  // payload, boundaries, checksum
    std::vector<uint8_t> bad = bytes_;
    bad[at] ^= 0x10;
    EXPECT_EQ(refusal(bad), path_ + ": checksum mismatch (file corrupted?)") << "byte " << at;
  }
}

TEST_F(ColourTableFileRefusal, WrongMagic) {
  std::vector<uint8_t> bad = bytes_;
  bad[0] = 'X';
  EXPECT_EQ(refusal(bad), path_ + ": not a colour table (bad magic; expected \"LGCOLTAB\")");
  EXPECT_EQ(refusal({'P', 'K'}), path_ + ": not a colour table (bad magic; expected \"LGCOLTAB\")");
  EXPECT_EQ(refusal({}), path_ + ": not a colour table (bad magic; expected \"LGCOLTAB\")");
}

TEST_F(ColourTableFileRefusal, WrongVersion) {
  std::vector<uint8_t> bad = bytes_;
  bad[8] = 2;
  EXPECT_EQ(refusal(bad), path_ + ": unsupported colour table version 2 (this build reads version 1)");
}

TEST_F(ColourTableFileRefusal, TrailingBytes) {
  std::vector<uint8_t> bad = bytes_;
  bad.push_back(0);
  EXPECT_NE(refusal(bad).find(path_ + ": trailing bytes"), std::string::npos);
}

TEST_F(ColourTableFileRefusal, InvalidClassEvenWithAValidChecksum) {
  std::vector<uint8_t> bad = bytes_;
  bad[bad.size() - 5] = 200;  // the last cell: plane 13, u 255, v 255
  rewrite_crc(bad);
  EXPECT_EQ(refusal(bad), path_ + ": invalid colour class 200 in plane 13 (u 255, v 255)");
}

TEST_F(ColourTableFileRefusal, BadBoundariesEvenWithAValidChecksum) {
  std::vector<uint8_t> bad = bytes_;
  bad[22] = 0;  // boundary 1 (16) -> 0: not increasing
  bad[23] = 0;
  rewrite_crc(bad);
  EXPECT_NE(refusal(bad).find(path_ + ": plane boundaries: not strictly increasing"), std::string::npos);
}

TEST(ColourTableFile, MissingFileNamesThePath) {
  const std::string path = temp_path("does_not_exist.lct");
  const Expected<ColourTable> t = ColourTable::load(path);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message().rfind(path + ": cannot open", 0), 0u) << t.status().message();
}

TEST(ColourTableFile, SaveIntoAMissingDirectoryFails) {
  const Status s = ColourTable().save("/nonexistent-dir-legged/colours.lct");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind("/nonexistent-dir-legged/colours.lct: cannot write", 0), 0u) << s.message();
}

}  // namespace
}  // namespace legged::robot::vision
