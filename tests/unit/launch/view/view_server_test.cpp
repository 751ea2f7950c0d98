// The view server's answers to good and bad requests over real sockets on
// 127.0.0.1, and that it keeps serving after each bad one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "launch/view/view_server.h"
#include "tests/unit/launch/view/raw_client.h"

namespace legged::launch::view {
namespace {

using test::http_get;
using test::http_status;
using test::RawClient;

// Records what a channel was told; can push frames to its clients.
class RecordingChannel : public WebSocketChannel {
 public:
  void on_open(const std::shared_ptr<ClientSession>& s) override {
    std::lock_guard<std::mutex> lock(mu);
    sessions.push_back(s);
    ++opened;
  }
  void on_text(const std::shared_ptr<ClientSession>& s, const std::string& text) override {
    std::lock_guard<std::mutex> lock(mu);
    texts.push_back(text);
    s->offer(FrameSlot::kState, "echo:" + text);
  }
  void on_close(const std::shared_ptr<ClientSession>&) override { ++closed; }
  std::mutex mu;
  std::vector<std::shared_ptr<ClientSession>> sessions;
  std::vector<std::string> texts;
  std::atomic<int> opened{0};
  std::atomic<int> closed{0};
};

class ViewServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("view-server-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "index.html") << "<html>index</html>";
    std::ofstream(dir_ / "app.js") << "let x = 1;";
    std::ofstream(dir_ / "other.html") << "<html>other</html>";
    ViewServerOptions o;
    o.web_dir = dir_.string();
    o.max_header_bytes = 8192;
    auto s = ViewServer::start(o);
    ASSERT_TRUE(s.ok()) << s.status().message();
    server_ = std::move(*s);
    server_->add_websocket("/ws/test", &channel_);
    server_->add_page("/other", "other.html");
    server_->add_http("/api/echo", [](const std::string& q) { return HttpReply{200, "text/plain", "q=" + q}; });
  }
  void TearDown() override {
    server_.reset();
    std::filesystem::remove_all(dir_);
  }
  // The server still answers a good request.
  void expect_serving() {
    const std::string r = http_get(server_->port(), "/");
    EXPECT_EQ(http_status(r), 200);
    EXPECT_NE(r.find("<html>index</html>"), std::string::npos);
  }
  std::filesystem::path dir_;
  RecordingChannel channel_;
  std::unique_ptr<ViewServer> server_;
};

TEST_F(ViewServerTest, ServesTheIndexFilesPagesAndEndpoints) {
  EXPECT_GT(server_->port(), 0);
  EXPECT_EQ(server_->url(), "http://127.0.0.1:" + std::to_string(server_->port()) + "/");
  expect_serving();
  const std::string js = http_get(server_->port(), "/app.js");
  EXPECT_EQ(http_status(js), 200);
  EXPECT_NE(js.find("text/javascript"), std::string::npos);
  EXPECT_NE(js.find("let x = 1;"), std::string::npos);
  EXPECT_NE(http_get(server_->port(), "/other").find("<html>other</html>"), std::string::npos);
  EXPECT_NE(http_get(server_->port(), "/api/echo?a=1").find("q=a=1"), std::string::npos);
}

TEST_F(ViewServerTest, UnknownPathsAre404) {
  EXPECT_EQ(http_status(http_get(server_->port(), "/missing.js")), 404);
  EXPECT_EQ(http_status(http_get(server_->port(), "/sub/app.js")), 404);
  EXPECT_EQ(http_status(http_get(server_->port(), "/.hidden")), 404);
  EXPECT_EQ(http_status(http_get(server_->port(), "/ws/test")), 404);  // not an upgrade
  expect_serving();
}

TEST_F(ViewServerTest, DotDotInPathsIs400) {
  for (const char* p : {"/../etc/passwd", "/a/../app.js", "/%2e%2e/app.js", "/..", "/x/%2E%2E/y"}) {
    EXPECT_EQ(http_status(http_get(server_->port(), p)), 400) << p;
  }
  expect_serving();
}

TEST_F(ViewServerTest, OtherMethodsAre405) {
  RawClient c(server_->port());
  ASSERT_TRUE(c.ok());
  c.send_bytes("POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(http_status(c.read_until("\r\n\r\n", 2000)), 405);
  expect_serving();
}

TEST_F(ViewServerTest, OversizedHeadersAreRefused) {
  RawClient c(server_->port());
  ASSERT_TRUE(c.ok());
  c.send_bytes("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(64 * 1024, 'a') + "\r\n\r\n");
  const std::string r = c.read_until("\r\n\r\n", 3000);
  // Either an error status or the connection closed without an answer; never a page.
  const int status = http_status(r);
  EXPECT_TRUE(status >= 400 || (status == 0 && c.closed_within(2000))) << r.substr(0, 80);
  expect_serving();
}

TEST_F(ViewServerTest, WebSocketTextReachesTheChannelAndFramesComeBack) {
  RawClient c(server_->port());
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(c.upgrade("/ws/test"));
  ASSERT_TRUE(c.send_bytes(RawClient::frame(0x81, "hello")));
  EXPECT_EQ(c.read_frame(2000), "echo:hello");
  EXPECT_EQ(channel_.opened.load(), 1);
}

TEST_F(ViewServerTest, MalformedWebSocketFramesCloseThatConnection) {
  struct Bad {
    const char* what;
    std::string bytes;
  };
  const std::vector<Bad> bad = {
      {"reserved opcode 3", RawClient::frame(0x83, "x")},
      {"reserved opcode 0xB", RawClient::frame(0x8B, "x")},
      {"binary frame", RawClient::frame(0x82, "x")},
      {"fragment without FIN", RawClient::frame(0x01, "part")},
      {"continuation without a start", RawClient::frame(0x80, "part")},
      {"oversized text", RawClient::frame(0x81, std::string(kMaxClientMessageBytes + 1, 'a'))},
  };
  for (const Bad& b : bad) {
    RawClient c(server_->port());
    ASSERT_TRUE(c.ok());
    ASSERT_TRUE(c.upgrade("/ws/test")) << b.what;
    c.send_bytes(b.bytes);
    EXPECT_TRUE(c.closed_within(3000)) << b.what;
  }
  // Another client on the same channel is still served.
  RawClient good(server_->port());
  ASSERT_TRUE(good.upgrade("/ws/test"));
  ASSERT_TRUE(good.send_bytes(RawClient::frame(0x81, "still")));
  EXPECT_EQ(good.read_frame(2000), "echo:still");
  expect_serving();
  for (int i = 0; i < 100 && channel_.closed.load() < static_cast<int>(bad.size()); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(channel_.closed.load(), static_cast<int>(bad.size()));
}

TEST_F(ViewServerTest, AClientThatNeverReadsNeverBlocksTheOfferer) {
  RawClient stalled(server_->port());
  ASSERT_TRUE(stalled.upgrade("/ws/test"));
  for (int i = 0; i < 100 && channel_.opened.load() < 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::shared_ptr<ClientSession> session;
  {
    std::lock_guard<std::mutex> lock(channel_.mu);
    ASSERT_EQ(channel_.sessions.size(), 1u);
    session = channel_.sessions[0];
  }
  // 500 frames of 256 KiB (125 MiB) offered to a client that reads nothing:
  // the socket buffers fill after a few, and every offer must still return
  // at once. An offer that waited for the client would wait for civetweb's
  // 10 s send timeout; the bounds leave room for a loaded machine.
  const std::string big(256 * 1024, 'f');
  const auto t0 = std::chrono::steady_clock::now();
  double slowest_ms = 0.0;
  for (int i = 0; i < 500; ++i) {
    const auto a = std::chrono::steady_clock::now();
    session->offer(FrameSlot::kState, big);
    slowest_ms = std::max(slowest_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(slowest_ms, 1000.0);
  EXPECT_LT(total_ms, 5000.0);
  expect_serving();
}

TEST(ViewServerStart, AMissingWebDirectoryOrABadPortIsAnError) {
  ViewServerOptions o;
  o.web_dir = "/nonexistent/view-web";
  auto s = ViewServer::start(o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("/nonexistent/view-web"), std::string::npos);
  o.web_dir = std::filesystem::temp_directory_path().string();
  o.port = 70000;
  EXPECT_FALSE(ViewServer::start(o).ok());
}

}  // namespace
}  // namespace legged::launch::view
