#include "launch/view/view_server.h"

#include <civetweb.h>

#include <algorithm>
#include <filesystem>

#include "launch/view/client_session.h"
#include "launch/view/static_files.h"

namespace legged::launch::view {

struct ViewServer::Route {
  ViewServer* server;
  WebSocketChannel* channel;
};

namespace {

int silent_log(const struct mg_connection*, const char*) { return 1; }

void send_reply(mg_connection* conn, const HttpReply& r, bool head) {
  mg_response_header_start(conn, r.status);
  mg_response_header_add(conn, "Content-Type", r.content_type.c_str(), -1);
  mg_response_header_add(conn, "Cache-Control", "no-store", -1);
  mg_response_header_add(conn, "Content-Length", std::to_string(r.body.size()).c_str(), -1);
  mg_response_header_send(conn);
  if (!head && !r.body.empty()) mg_write(conn, r.body.data(), r.body.size());
}

HttpReply text_reply(int status, const std::string& what) { return {status, "text/plain; charset=utf-8", what + "\n"}; }

// civetweb's global set-up, once per process (thread-safe static init).
void init_library_once() {
  static const unsigned features = mg_init_library(0);
  (void)features;
}

}  // namespace

Expected<std::unique_ptr<ViewServer>> ViewServer::start(const ViewServerOptions& options) {
  if (!std::filesystem::is_directory(options.web_dir)) {
    return Status::Error("view: the page's files are missing (" + options.web_dir + " is not a directory)");
  }
  if (options.port < 0 || options.port > 65535) {
    return Status::Error("--view-port: " + std::to_string(options.port) + " is not a port (0..65535)");
  }
  init_library_once();
  std::unique_ptr<ViewServer> s(new ViewServer());
  s->options_ = options;
  const std::string listen = options.bind_address + ":" + std::to_string(options.port);
  const std::string threads = std::to_string(options.worker_threads);
  const std::string header_bytes = std::to_string(options.max_header_bytes);
  const char* mg_options[] = {"listening_ports", listen.c_str(),
                              "num_threads", threads.c_str(),
                              "max_request_size", header_bytes.c_str(),
                              "request_timeout_ms", "10000",
                              "websocket_timeout_ms", "30000",
                              "enable_websocket_ping_pong", "yes",
                              "enable_directory_listing", "no",
                              nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = silent_log;
  s->ctx_ = mg_start(&callbacks, s.get(), mg_options);
  if (!s->ctx_) return Status::Error("--view-bind/--view-port: cannot listen on " + listen);
  mg_server_port ports[4];
  const int n = mg_get_server_ports(s->ctx_, 4, ports);
  if (n < 1) return Status::Error("view: cannot tell which port " + listen + " got");
  s->port_ = ports[0].port;
  mg_set_request_handler(s->ctx_, "/", &ViewServer::on_request, s.get());
  return s;
}

ViewServer::~ViewServer() {
  if (ctx_) mg_stop(ctx_);  // closes every connection; close handlers run
  std::vector<std::shared_ptr<ClientSessionImpl>> sessions;
  {
    std::lock_guard<std::mutex> lock(mu_);
    sessions.swap(sessions_);
  }
  for (auto& s : sessions) {
    s->close();
    s->join();
  }
}

std::string ViewServer::url() const {
  return "http://" + options_.bind_address + ":" + std::to_string(port_) + "/";
}

void ViewServer::add_page(const std::string& path, const std::string& file) {
  std::lock_guard<std::mutex> lock(mu_);
  pages_[path] = file;
}

void ViewServer::add_http(const std::string& path, HttpHandler handler) {
  std::lock_guard<std::mutex> lock(mu_);
  http_[path] = std::move(handler);
}

void ViewServer::add_websocket(const std::string& path, WebSocketChannel* channel) {
  Route* route = nullptr;
  {
    std::lock_guard<std::mutex> lock(mu_);
    routes_.push_back(std::make_unique<Route>(Route{this, channel}));
    route = routes_.back().get();
  }
  mg_set_websocket_handler(ctx_, path.c_str(), &ViewServer::on_ws_connect, &ViewServer::on_ws_ready,
                           &ViewServer::on_ws_data, &ViewServer::on_ws_close, route);
}

int ViewServer::on_request(mg_connection* conn, void* self) { return static_cast<ViewServer*>(self)->answer(conn); }

int ViewServer::answer(mg_connection* conn) {
  const mg_request_info* ri = mg_get_request_info(conn);
  const std::string method = ri->request_method ? ri->request_method : "";
  const std::string path = ri->local_uri_raw ? ri->local_uri_raw : "";
  const bool head = method == "HEAD";
  HttpReply reply;
  if (check_request_path(path) != PathCheck::kOk) {
    reply = text_reply(400, "bad request: the path must not contain '..'");
  } else if (method != "GET" && !head) {
    reply = text_reply(405, "method not allowed: only GET and HEAD");
  } else {
    HttpHandler handler;
    std::optional<std::string> file;
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (auto h = http_.find(path); h != http_.end()) handler = h->second;
      if (auto p = pages_.find(path); p != pages_.end()) file = p->second;
    }
    if (handler) {
      reply = handler(ri->query_string ? ri->query_string : "");
    } else {
      if (!file) file = static_file_name(path);
      std::optional<std::string> body = file ? read_static_file(options_.web_dir, *file) : std::nullopt;
      reply = body ? HttpReply{200, content_type_for(*file), std::move(*body)} : text_reply(404, "not found: " + path);
    }
  }
  send_reply(conn, reply, head);
  return reply.status;
}

int ViewServer::on_ws_connect(const mg_connection*, void*) { return 0; }

void ViewServer::on_ws_ready(mg_connection* conn, void* r) {
  auto* route = static_cast<Route*>(r);
  ViewServer* self = route->server;
  self->reap_finished_sessions();
  std::shared_ptr<ClientSessionImpl> session;
  {
    std::lock_guard<std::mutex> lock(self->mu_);
    session = std::make_shared<ClientSessionImpl>(self->next_session_id_++, conn);
    self->sessions_.push_back(session);
  }
  mg_set_user_connection_data(conn, session.get());
  session->start();
  route->channel->on_open(session);
}

int ViewServer::on_ws_data(mg_connection* conn, int bits, char* data, size_t len, void* r) {
  auto* route = static_cast<Route*>(r);
  auto* raw = static_cast<ClientSessionImpl*>(mg_get_user_connection_data(conn));
  if (!raw) return 0;
  const bool fin = (bits & 0x80) != 0;
  const int opcode = bits & 0x0f;
  switch (opcode) {
    case MG_WEBSOCKET_OPCODE_TEXT: {
      if (!fin || len > kMaxClientMessageBytes) return 0;  // fragmented or oversized: not ours
      std::shared_ptr<ClientSessionImpl> session;
      {
        std::lock_guard<std::mutex> lock(route->server->mu_);
        for (auto& s : route->server->sessions_) {
          if (s.get() == raw) session = s;
        }
      }
      if (!session) return 0;
      route->channel->on_text(session, std::string(data, len));
      return 1;
    }
    case MG_WEBSOCKET_OPCODE_PING:
      raw->write_control(MG_WEBSOCKET_OPCODE_PONG, data, len);
      return 1;
    case MG_WEBSOCKET_OPCODE_PONG:
      return 1;
    default:  // close, binary, continuation, reserved opcodes
      return 0;
  }
}

void ViewServer::on_ws_close(const mg_connection* conn, void* r) {
  auto* route = static_cast<Route*>(r);
  auto* raw = static_cast<ClientSessionImpl*>(mg_get_user_connection_data(conn));
  if (!raw) return;
  std::shared_ptr<ClientSessionImpl> session;
  {
    std::lock_guard<std::mutex> lock(route->server->mu_);
    for (auto& s : route->server->sessions_) {
      if (s.get() == raw) session = s;
    }
  }
  if (!session) return;
  session->close();
  route->channel->on_close(session);
}

void ViewServer::reap_finished_sessions() {
  std::vector<std::shared_ptr<ClientSessionImpl>> done;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = std::stable_partition(sessions_.begin(), sessions_.end(),
                                    [](const auto& s) { return !s->closed(); });
    done.assign(std::make_move_iterator(it), std::make_move_iterator(sessions_.end()));
    sessions_.erase(it, sessions_.end());
  }
  for (auto& s : done) {
    s->close();
    s->join();
  }
}

}  // namespace legged::launch::view
