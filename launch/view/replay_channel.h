// The replay's WebSocket channel (/ws/match, as live): every client gets
// the hello with the log's timeline (replay_index.h) and the frame of the
// first tick; the page keeps its own play clock and asks for the tick it
// shows with {"seek": N}, answered by the frame of tick N (clamped into the
// log). A newer answer replaces one the client has not read yet.
//
// Threading: handlers on the server's worker threads; the index is read only.
// `index` and `field` must outlive the channel.
#pragma once

#include <string>

#include "common/field/field_model.h"
#include "launch/view/replay_index.h"
#include "launch/view/view_endpoint.h"

namespace legged::launch::view {

class ReplayChannel : public WebSocketChannel {
 public:
  ReplayChannel(const ReplayIndex& index, const FieldModel& field);
  void on_open(const std::shared_ptr<ClientSession>& session) override;
  void on_text(const std::shared_ptr<ClientSession>& session, const std::string& text) override;
  void on_close(const std::shared_ptr<ClientSession>&) override {}

 private:
  const ReplayIndex& index_;
  std::string hello_;
};

}  // namespace legged::launch::view
