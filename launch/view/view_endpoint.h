// What a page of the view server is made of, so that a data source (the
// live match, a replay, the tournament) plugs in without touching the
// server: static files it names, HTTP endpoints answering GET, and
// WebSocket channels.
//
// Threading: handlers are called from the server's worker threads, several
// at once (one per connection); they must guard what they share. A
// ClientSession's offer() never blocks: each session has one slot per
// FrameSlot holding the newest frame, and its own sender thread writes it;
// a frame not yet sent is replaced by a newer one (older frames are
// dropped), so a client that reads slowly or never only ever costs one
// pending frame per slot.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace legged::launch::view {

// A session's independent frame slots: a newer frame replaces only a
// pending frame of its own slot.
enum class FrameSlot { kState, kCamera, kInfo };
inline constexpr int kFrameSlots = 3;

class ClientSession {
 public:
  virtual ~ClientSession() = default;
  // Queues `text` as the next WebSocket text message of `slot`, replacing
  // one still pending there. Never blocks; ignored after the client left.
  virtual void offer(FrameSlot slot, std::string text) = 0;
  // Unique per server run, from 1.
  virtual int id() const = 0;
  // Nothing of `slot` is pending or being written: what was offered there
  // has been handed to the connection, or the client is gone.
  virtual bool slot_sent(FrameSlot slot) const = 0;
};

// A WebSocket channel at one path. on_open is called once per client before
// any on_text; on_close once, after which the session may not be used (the
// server keeps it alive until on_close returns).
class WebSocketChannel {
 public:
  virtual ~WebSocketChannel() = default;
  virtual void on_open(const std::shared_ptr<ClientSession>& session) = 0;
  virtual void on_text(const std::shared_ptr<ClientSession>& session, const std::string& text) = 0;
  virtual void on_close(const std::shared_ptr<ClientSession>& session) = 0;
};

struct HttpReply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

// Answers a GET of its path; `query` is the raw query string (may be empty).
using HttpHandler = std::function<HttpReply(const std::string& query)>;

}  // namespace legged::launch::view
