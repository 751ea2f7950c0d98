#include "common/journal/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace legged::journal {

namespace {

constexpr char kMagic[8] = {'L', 'G', 'J', 'R', 'N', 'L', '0', '1'};
constexpr size_t kHeaderBytes = 9;  // length, crc, type
// A record longer than this is taken for garbage (a torn length field).
constexpr uint32_t kMaxPayloadBytes = 64u << 20;

std::array<uint32_t, 256> make_crc_table() {
  std::array<uint32_t, 256> t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

uint32_t load_u32(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

Status write_all(int fd, const char* data, size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Status::Error(path + ": cannot write the journal: " + std::strerror(errno));
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return Status::Ok();
}

}  // namespace

uint32_t crc32(uint32_t crc, const void* data, size_t size) {
  static const std::array<uint32_t, 256> table = make_crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

Expected<Contents> read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot read the journal");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return Status::Error(path + ": not a legged journal");
  }
  Contents c;
  size_t pos = sizeof kMagic;
  while (bytes.size() - pos >= kHeaderBytes) {
    const uint32_t length = load_u32(bytes.data() + pos);
    const uint32_t crc = load_u32(bytes.data() + pos + 4);
    if (length > kMaxPayloadBytes || bytes.size() - pos - kHeaderBytes < length) break;
    const char* body = bytes.data() + pos + 8;  // type byte + payload
    if (crc32(0, body, length + 1) != crc) break;
    c.records.push_back(Record{static_cast<uint8_t>(body[0]), std::string(body + 1, length)});
    pos += kHeaderBytes + length;
  }
  c.valid_bytes = pos;
  c.torn_tail = pos != bytes.size();
  return c;
}

Expected<std::unique_ptr<Writer>> Writer::create(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::Error(path + ": cannot create the journal: " + std::strerror(errno));
  std::unique_ptr<Writer> w(new Writer(fd, path, 0));
  w->buffer_.assign(kMagic, sizeof kMagic);
  if (Status s = w->flush(); !s.ok()) return s;
  return w;
}

Expected<std::unique_ptr<Writer>> Writer::open_for_append(const std::string& path, const Contents& contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return Status::Error(path + ": cannot open the journal: " + std::strerror(errno));
  std::unique_ptr<Writer> w(new Writer(fd, path, contents.valid_bytes));
  if (::ftruncate(fd, static_cast<off_t>(contents.valid_bytes)) != 0 ||
      ::lseek(fd, static_cast<off_t>(contents.valid_bytes), SEEK_SET) < 0) {
    return Status::Error(path + ": cannot cut the journal's torn tail: " + std::strerror(errno));
  }
  return w;
}

Writer::~Writer() {
  flush();
  if (fd_ >= 0) ::close(fd_);
}

void Writer::append(uint8_t type, const void* data, size_t size) {
  char header[kHeaderBytes];
  const auto length = static_cast<uint32_t>(size);
  uint32_t crc = crc32(0, &type, 1);
  crc = crc32(crc, data, size);  // chained: the CRC of type byte + payload
  std::memcpy(header, &length, 4);
  std::memcpy(header + 4, &crc, 4);
  header[8] = static_cast<char>(type);
  buffer_.append(header, kHeaderBytes);
  buffer_.append(static_cast<const char*>(data), size);
}

Status Writer::flush() {
  if (buffer_.empty()) return Status::Ok();
  Status s = write_all(fd_, buffer_.data(), buffer_.size(), path_);
  if (s.ok()) bytes_written_ += buffer_.size();
  buffer_.clear();
  return s;
}

}  // namespace legged::journal
