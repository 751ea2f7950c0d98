// The MCAP container's building blocks (MCAP specification, major version
// 0): the magic, the record opcodes, and little-endian encoding of its
// primitive fields into a byte buffer and back.
//
// A record is <opcode u8><content length u64><content>. Strings are
// <length u32><UTF-8 bytes>, byte arrays <length u32><bytes> (a Chunk's
// records <length u64><bytes>), maps and arrays <byte length u32><entries>.
// McapBytesOut appends to a std::string it owns; McapBytesIn reads a view
// it does not own, and every read reports whether the bytes were there, so
// a short or corrupt buffer is an error value, never a read past its end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace legged::matchlog::mcap {

inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr size_t kMagicSize = sizeof kMagic;
inline constexpr size_t kRecordPrefixSize = 1 + 8;  // opcode, content length

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Footer content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr size_t kFooterContentSize = 8 + 8 + 4;
inline constexpr size_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;

class McapBytesOut {
 public:
  void u8(uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u16(uint16_t v) { little_endian(v, 2); }
  void u32(uint32_t v) { little_endian(v, 4); }
  void u64(uint64_t v) { little_endian(v, 8); }
  void raw(std::string_view b) { bytes_.append(b.data(), b.size()); }
  void str(std::string_view s) {
    u32(static_cast<uint32_t>(s.size()));
    raw(s);
  }
  // A whole record: opcode, content length, content.
  void record(Opcode op, std::string_view content) {
    u8(static_cast<uint8_t>(op));
    u64(content.size());
    raw(content);
  }
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }
  size_t size() const { return bytes_.size(); }
  void clear() { bytes_.clear(); }

 private:
  void little_endian(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
  }
  std::string bytes_;
};

class McapBytesIn {
 public:
  explicit McapBytesIn(std::string_view bytes) : bytes_(bytes) {}
  bool u8(uint8_t* v) { return little_endian(v, 1); }
  bool u16(uint16_t* v) { return little_endian(v, 2); }
  bool u32(uint32_t* v) { return little_endian(v, 4); }
  bool u64(uint64_t* v) { return little_endian(v, 8); }
  bool raw(size_t n, std::string_view* out) {
    if (n > remaining()) return false;
    *out = bytes_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  bool str(std::string_view* out) {
    uint32_t n = 0;
    return u32(&n) && raw(n, out);
  }
  bool skip(size_t n) {
    if (n > remaining()) return false;
    pos_ += n;
    return true;
  }
  size_t remaining() const { return bytes_.size() - pos_; }
  size_t position() const { return pos_; }
  std::string_view rest() const { return bytes_.substr(pos_); }

 private:
  template <typename T>
  bool little_endian(T* v, int n) {
    if (static_cast<size_t>(n) > remaining()) return false;
    uint64_t x = 0;
    for (int i = 0; i < n; ++i) x |= static_cast<uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    pos_ += static_cast<size_t>(n);
    *v = static_cast<T>(x);
    return true;
  }
  std::string_view bytes_;
  size_t pos_ = 0;
};

}  // namespace legged::matchlog::mcap
