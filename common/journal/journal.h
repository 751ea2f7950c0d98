// An append-only journal of records, for rebuilding a process's state by
// replaying its inputs (DESIGN section 11: durability by replay).
//
// File format: the 8-byte magic "LGJRNL01", then records, each
//   u32 payload length | u32 CRC-32 of (type byte + payload) | u8 type | payload
// little-endian. A record is valid only when whole and its CRC matches; the
// first invalid record ends the journal (a crash mid-append leaves a torn
// tail, which the reader reports and open_for_append cuts off).
//
// Durability contract: append() only buffers; flush() hands every buffered
// byte to the kernel with write(2). After flush() returns Ok, the records
// survive the death of this process (SIGKILL included), though not a crash
// of the machine (no fsync). A writer calls flush() before publishing any
// output that depends on the records (write-ahead).
//
// Thread-safety: a JournalWriter is used by one thread at a time. Errors
// are values; nothing throws.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged::journal {

struct Record {
  uint8_t type = 0;
  std::string payload;  // raw bytes
};

struct Contents {
  std::vector<Record> records;  // every valid record, in order
  uint64_t valid_bytes = 0;     // file offset just past the last valid record
  bool torn_tail = false;       // bytes after valid_bytes did not form a valid record
};

// Reads a whole journal. Errors: the file cannot be read, or it does not
// start with the magic ("<path>: not a legged journal").
Expected<Contents> read(const std::string& path);

class Writer {
 public:
  // Creates (or truncates) `path` and writes the magic.
  static Expected<std::unique_ptr<Writer>> create(const std::string& path);
  // Opens an existing journal to go on appending after its last valid
  // record: a torn tail (contents.valid_bytes < file size) is cut off.
  static Expected<std::unique_ptr<Writer>> open_for_append(const std::string& path, const Contents& contents);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void append(uint8_t type, const void* data, size_t size);
  void append(uint8_t type, const std::string& payload) { append(type, payload.data(), payload.size()); }
  // write(2)s everything appended since the last flush.
  Status flush();
  uint64_t bytes_written() const { return bytes_written_; }
  const std::string& path() const { return path_; }

 private:
  Writer(int fd, std::string path, uint64_t size) : fd_(fd), path_(std::move(path)), bytes_written_(size) {}
  int fd_ = -1;
  std::string path_;
  std::string buffer_;
  uint64_t bytes_written_ = 0;
};

uint32_t crc32(uint32_t crc, const void* data, size_t size);

}  // namespace legged::journal
