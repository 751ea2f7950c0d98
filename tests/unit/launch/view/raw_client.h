// A raw TCP client for the view server's tests: plain sockets on
// 127.0.0.1, so the tests send exactly the bytes they mean, bad ones too.
// Every read is bounded by a timeout; nothing here throws.
#pragma once

#include <cstdint>
#include <string>

namespace legged::launch::view::test {

class RawClient {
 public:
  explicit RawClient(int port);  // connects; ok() says whether it did
  ~RawClient();
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool ok() const { return fd_ >= 0; }
  bool send_bytes(const std::string& bytes);
  // Reads until `until` appears, the peer closes, or timeout_ms passes.
  std::string read_until(const std::string& until, int timeout_ms);
  // True when the peer closed the connection within timeout_ms (reading
  // and discarding whatever arrives first).
  bool closed_within(int timeout_ms);
  // Does the WebSocket handshake on `path`; true on "101".
  bool upgrade(const std::string& path);
  // A masked client frame with the given first byte (FIN, RSV, opcode).
  static std::string frame(uint8_t first_byte, const std::string& payload);
  // Reads one server frame's payload (unmasked, up to 64 KiB lengths and
  // the 64-bit form); empty on timeout.
  std::string read_frame(int timeout_ms);

 private:
  int fd_ = -1;
  std::string buffered_;
};

// The status code of an HTTP response ("HTTP/1.1 404 ..." -> 404), 0 if none.
int http_status(const std::string& response);
// GET `path` on a fresh connection; the whole response.
std::string http_get(int port, const std::string& path);

}  // namespace legged::launch::view::test
