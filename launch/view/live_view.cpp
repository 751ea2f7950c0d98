#include "launch/view/live_view.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <optional>
#include <thread>

#include "launch/command_configs.h"
#include "launch/view/live_channel.h"
#include "launch/view/live_source.h"
#include "launch/view/view_server.h"
#include "robot/vision/default_colour_table.h"

namespace legged::launch::view {

namespace {

// The lowest CPU priority: the view's threads run on what the match leaves.
constexpr int kViewNice = 19;

}  // namespace

Expected<std::unique_ptr<LiveView>> LiveView::start(const LiveViewDef& def) {
  // Every thread of the view is made from this one and inherits its
  // priority: Fast DDS's threads of the view's participant and readers,
  // the publisher, civetweb's workers and the clients' senders.
  std::optional<Expected<std::unique_ptr<LiveView>>> out;
  std::thread maker([&] {
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kViewNice);
    out.emplace(start_here(def));
  });
  maker.join();
  return std::move(*out);
}

Expected<std::unique_ptr<LiveView>> LiveView::start_here(const LiveViewDef& def) {
  auto configs = load_command_configs("view", def.config_dir);
  if (!configs) return configs.status();
  // Without a table an image match's camera view says so; the rest works.
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  std::shared_ptr<const robot::vision::ColourTable> shared_table = table ? *table : nullptr;
  std::unique_ptr<LiveView> v(new LiveView());
  auto source = LiveSource::create(def.domain_id, def.dds_profile);
  if (!source) return Status::Error("view: cannot join DDS domain " + std::to_string(def.domain_id) + ": " +
                                    source.status().message());
  v->source_ = std::move(*source);
  v->channel_ = std::make_unique<LiveChannel>(*v->source_, configs->field, configs->robot, shared_table,
                                              configs->robot_distance);
  ViewServerOptions so;
  so.bind_address = def.serve.bind_address;
  so.port = def.serve.port;
  so.web_dir = def.web_dir;
  auto server = ViewServer::start(so);
  if (!server) return server.status();
  v->server_ = std::move(*server);
  v->server_->add_websocket("/ws/match", v->channel_.get());
  return v;
}

LiveView::~LiveView() {
  server_.reset();
  channel_.reset();
  source_.reset();
}

std::string LiveView::url() const { return server_->url(); }

bool LiveView::wait_final_frame_sent(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!channel_->final_frame_sent()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace legged::launch::view
