// The view's HTTP and WebSocket server (civetweb): serves the page's
// static files from a web directory, the HTTP endpoints and WebSocket
// channels that data sources register (view_endpoint.h), and answers bad
// requests with an error while it keeps serving:
//   - a path with a ".." segment (also percent-encoded): 400;
//   - a method other than GET or HEAD: 405;
//   - an unknown path, or a file name outside [A-Za-z0-9._-]: 404;
//   - a request whose headers exceed max_header_bytes: refused by civetweb
//     (an error status or the connection closed);
//   - a WebSocket frame with a reserved opcode, a binary or fragmented
//     frame, or a text message over kMaxClientMessageBytes: that connection
//     is closed.
// Binds bind_address (default 127.0.0.1) on `port` (0: a free one, see
// port()).
//
// Threading: civetweb's worker threads call the handlers; every WebSocket
// client also has a sender thread of its own (client_session.h), so a
// client that never reads blocks only its own sender. Registration is
// allowed before and after start. Destruction stops the server: every
// connection is closed (channels get on_close) and every sender joined.
// Channels must outlive the server.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "launch/view/view_endpoint.h"

struct mg_context;
struct mg_connection;

namespace legged::launch::view {

class ClientSessionImpl;

inline constexpr size_t kMaxClientMessageBytes = 64 * 1024;

struct ViewServerOptions {
  std::string bind_address = "127.0.0.1";
  int port = 0;                  // 0: any free port
  std::string web_dir;           // the page's static files
  int max_header_bytes = 16384;  // a request's line and headers together
  int worker_threads = 24;       // each open WebSocket holds one
};

class ViewServer {
 public:
  // Starts listening; an error names the address when it cannot bind or
  // the web directory is missing.
  static Expected<std::unique_ptr<ViewServer>> start(const ViewServerOptions& options);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const { return port_; }
  // http://ADDRESS:PORT/
  std::string url() const;

  // GET `path` (exact, e.g. "/tournament") serves `file` of the web directory.
  void add_page(const std::string& path, const std::string& file);
  // GET `path` (exact, e.g. "/api/tournament") is answered by `handler`.
  void add_http(const std::string& path, HttpHandler handler);
  // A WebSocket channel at `path` (exact, e.g. "/ws/match"); not owned.
  void add_websocket(const std::string& path, WebSocketChannel* channel);

 private:
  struct Route;
  ViewServer() = default;
  static int on_request(mg_connection* conn, void* self);
  int answer(mg_connection* conn);
  static int on_ws_connect(const mg_connection* conn, void* route);
  static void on_ws_ready(mg_connection* conn, void* route);
  static int on_ws_data(mg_connection* conn, int bits, char* data, size_t len, void* route);
  static void on_ws_close(const mg_connection* conn, void* route);
  void reap_finished_sessions();

  ViewServerOptions options_;
  mg_context* ctx_ = nullptr;
  int port_ = 0;
  std::mutex mu_;  // guards the maps and sessions_
  std::map<std::string, std::string> pages_;
  std::map<std::string, HttpHandler> http_;
  std::vector<std::unique_ptr<Route>> routes_;
  std::vector<std::shared_ptr<ClientSessionImpl>> sessions_;
  int next_session_id_ = 1;
};

}  // namespace legged::launch::view
