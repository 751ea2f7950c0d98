// The live view of a match on a DDS domain: the read-only participant
// (live_source.h), its WebSocket channel at /ws/match (live_channel.h) and
// the server (view_server.h) serving the page at "/". Started by
// `legged match --view` and `legged view --domain N`.
//
// Errors: a bad config, a DDS participant that cannot be created, or a
// server that cannot listen come back as Status (the caller reports them
// as bad input). Destruction stops the server, then the publisher, then
// the DDS readers.
//
// Threading: every thread of the view (its DDS participant's, the
// publisher, the server's) runs at the lowest CPU priority (nice 19), so
// on a busy machine the match's processes are served first; the view then
// shows the newest state a little later, never an older one.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "common/core/status.h"
#include "launch/view/view_options.h"

namespace legged::launch::view {

class LiveSource;
class LiveChannel;
class ViewServer;

struct LiveViewDef {
  int domain_id = 0;
  std::string dds_profile;
  std::string config_dir;   // field.yaml, robot.yaml
  std::string web_dir;      // the page's files (static_files.h default_web_dir())
  ViewServeOptions serve;
};

class LiveView {
 public:
  static Expected<std::unique_ptr<LiveView>> start(const LiveViewDef& def);
  ~LiveView();
  std::string url() const;
  // After the final whistle: waits until every connected page has been
  // sent a frame of the finished match, at most `timeout` (a stalled page
  // takes all of it). Returns whether they were all sent. The match never
  // waits for the view while it plays; this only delays the launcher's exit.
  bool wait_final_frame_sent(std::chrono::milliseconds timeout);
  ViewServer& server() { return *server_; }

 private:
  LiveView() = default;
  static Expected<std::unique_ptr<LiveView>> start_here(const LiveViewDef& def);
  std::unique_ptr<LiveSource> source_;
  std::unique_ptr<LiveChannel> channel_;
  std::unique_ptr<ViewServer> server_;
};

}  // namespace legged::launch::view
