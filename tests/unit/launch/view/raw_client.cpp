#include "tests/unit/launch/view/raw_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace legged::launch::view::test {

RawClient::RawClient(int port) {
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

RawClient::~RawClient() {
  if (fd_ >= 0) ::close(fd_);
}

bool RawClient::send_bytes(const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

std::string RawClient::read_until(const std::string& until, int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (until.empty() || buffered_.find(until) == std::string::npos) {
    const int left = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count());
    if (left <= 0) break;
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, left) <= 0) break;
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) break;
    buffered_.append(buf, static_cast<size_t>(n));
  }
  std::string out;
  const size_t at = until.empty() ? std::string::npos : buffered_.find(until);
  if (at == std::string::npos) {
    out.swap(buffered_);
  } else {
    out = buffered_.substr(0, at + until.size());
    buffered_.erase(0, at + until.size());
  }
  return out;
}

bool RawClient::closed_within(int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 50) < 0) return true;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return true;
    }
  }
  return false;
}

bool RawClient::upgrade(const std::string& path) {
  const std::string req = "GET " + path +
                          " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                          "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  if (!send_bytes(req)) return false;
  const std::string head = read_until("\r\n\r\n", 2000);
  return http_status(head) == 101;
}

std::string RawClient::frame(uint8_t first_byte, const std::string& payload) {
  std::string f;
  f.push_back(static_cast<char>(first_byte));
  const uint8_t mask[4] = {0x11, 0x22, 0x33, 0x44};
  if (payload.size() < 126) {
    f.push_back(static_cast<char>(0x80 | payload.size()));
  } else {
    f.push_back(static_cast<char>(0x80 | 126));
    f.push_back(static_cast<char>((payload.size() >> 8) & 0xff));
    f.push_back(static_cast<char>(payload.size() & 0xff));
  }
  for (uint8_t m : mask) f.push_back(static_cast<char>(m));
  for (size_t i = 0; i < payload.size(); ++i) f.push_back(static_cast<char>(payload[i] ^ mask[i % 4]));
  return f;
}

std::string RawClient::read_frame(int timeout_ms) {
  auto need = [&](size_t n) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (buffered_.size() < n && std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char buf[65536];
      const ssize_t r = ::recv(fd_, buf, sizeof buf, 0);
      if (r <= 0) return false;
      buffered_.append(buf, static_cast<size_t>(r));
    }
    return buffered_.size() >= n;
  };
  if (!need(2)) return "";
  size_t len = static_cast<uint8_t>(buffered_[1]) & 0x7f;
  size_t at = 2;
  if (len == 126) {
    if (!need(4)) return "";
    len = (static_cast<size_t>(static_cast<uint8_t>(buffered_[2])) << 8) | static_cast<uint8_t>(buffered_[3]);
    at = 4;
  } else if (len == 127) {
    if (!need(10)) return "";
    len = 0;
    for (int i = 0; i < 8; ++i) len = (len << 8) | static_cast<uint8_t>(buffered_[2 + static_cast<size_t>(i)]);
    at = 10;
  }
  if (!need(at + len)) return "";
  std::string payload = buffered_.substr(at, len);
  buffered_.erase(0, at + len);
  return payload;
}

int http_status(const std::string& response) {
  if (response.rfind("HTTP/1.", 0) != 0 || response.size() < 12) return 0;
  return std::atoi(response.substr(9, 3).c_str());
}

std::string http_get(int port, const std::string& path) {
  RawClient c(port);
  if (!c.ok()) return "";
  c.send_bytes("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  return c.read_until("\x01\x02never", 3000);
}

}  // namespace legged::launch::view::test
