// One WebSocket client of the view server: its frame slots (one pending
// frame per FrameSlot, the newest) and the sender thread that writes them
// to the connection, so that nobody who offers a frame ever waits for the
// client.
//
// Threading: offer() from any thread; the sender thread is the only one
// that writes frames; close() (the server's, when the connection ends)
// waits for a write in flight, after which the connection is never touched
// again. join() after close() waits for the sender thread to end. A write
// that fails (the client is gone, or civetweb's send timeout passed) stops
// the sender; further offers are dropped.
#pragma once

#include <array>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "launch/view/view_endpoint.h"

struct mg_connection;

namespace legged::launch::view {

class ClientSessionImpl : public ClientSession {
 public:
  ClientSessionImpl(int id, mg_connection* conn);
  ~ClientSessionImpl() override;

  void offer(FrameSlot slot, std::string text) override;
  int id() const override { return id_; }
  bool slot_sent(FrameSlot slot) const override;

  void start();   // starts the sender thread
  void close();   // the connection is ending: no write after this returns
  void join();    // after close(): waits for the sender thread
  bool closed() const;  // close() was called
  // Writes a control frame (pong) directly, under the same guard as frames.
  void write_control(int opcode, const char* data, size_t len);

 private:
  void send_loop();

  const int id_;
  mg_connection* conn_;
  mutable std::mutex mu_;  // slots_, closed_
  std::condition_variable wake_;
  std::array<std::optional<std::string>, kFrameSlots> slots_;
  bool closed_ = false;   // the connection ended (close())
  bool broken_ = false;   // a write failed: nothing more is sent
  std::optional<size_t> writing_;  // the slot whose text the sender is writing
  std::mutex write_mu_;  // held while writing to conn_
  bool conn_gone_ = false;  // under write_mu_
  std::thread sender_;
};

}  // namespace legged::launch::view
