#include "launch/view/client_session.h"

#include <civetweb.h>

namespace legged::launch::view {

ClientSessionImpl::ClientSessionImpl(int id, mg_connection* conn) : id_(id), conn_(conn) {}

ClientSessionImpl::~ClientSessionImpl() {
  close();
  join();
}

void ClientSessionImpl::start() { sender_ = std::thread([this] { send_loop(); }); }

void ClientSessionImpl::offer(FrameSlot slot, std::string text) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (closed_ || broken_) return;
    slots_[static_cast<size_t>(slot)] = std::move(text);
  }
  wake_.notify_one();
}

bool ClientSessionImpl::slot_sent(FrameSlot slot) const {
  const size_t i = static_cast<size_t>(slot);
  std::lock_guard<std::mutex> lock(mu_);
  return closed_ || broken_ || (!slots_[i] && writing_ != i);
}

bool ClientSessionImpl::closed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return closed_;
}

void ClientSessionImpl::close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
  }
  wake_.notify_one();
  std::lock_guard<std::mutex> lock(write_mu_);
  conn_gone_ = true;
}

void ClientSessionImpl::join() {
  if (sender_.joinable()) sender_.join();
}

void ClientSessionImpl::write_control(int opcode, const char* data, size_t len) {
  std::lock_guard<std::mutex> lock(write_mu_);
  if (!conn_gone_) mg_websocket_write(conn_, opcode, data, len);
}

void ClientSessionImpl::send_loop() {
  size_t next = 0;  // round robin over the slots, so no slot starves another
  while (true) {
    std::string text;
    {
      std::unique_lock<std::mutex> lock(mu_);
      wake_.wait(lock, [&] {
        if (closed_) return true;
        for (const auto& s : slots_) {
          if (s) return true;
        }
        return false;
      });
      if (closed_) return;
      // The info slot (a hello) goes first; the others take turns.
      const size_t info = static_cast<size_t>(FrameSlot::kInfo);
      for (size_t k = 0; k <= slots_.size(); ++k) {
        const size_t i = k == 0 ? info : (next + k - 1) % slots_.size();
        if (slots_[i]) {
          text = std::move(*slots_[i]);
          slots_[i].reset();
          writing_ = i;
          next = i + 1;
          break;
        }
      }
    }
    std::lock_guard<std::mutex> lock(write_mu_);
    if (conn_gone_) return;
    const bool written = mg_websocket_write(conn_, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size()) > 0;
    std::lock_guard<std::mutex> state(mu_);
    writing_.reset();
    if (!written) {
      conn_gone_ = true;  // the client is gone or stalled past the send timeout
      broken_ = true;
      return;
    }
  }
}

}  // namespace legged::launch::view
