#include "launch/view/view_command.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/matchlog/log_reader.h"
#include "launch/child_processes.h"
#include "launch/command_configs.h"
#include "launch/view/live_view.h"
#include "launch/view/replay_channel.h"
#include "launch/view/static_files.h"
#include "launch/view/view_server.h"

namespace legged::launch::view {

void add_view_options(CLI::App& sub, ViewOptions& o) {
  sub.description(
      "watch a match in the browser: live (--domain N, a match already running) or a replay of a\n"
      "match log (FILE, .jsonl or .mcap). Serves the page on 127.0.0.1 and prints its URL; Ctrl-C stops.\n"
      "Keys in a replay: space play/pause, left/right one tick (shift: one second), up/down speed,\n"
      "n/p next/previous event, g/G next/previous goal (docs/viewer.md)");
  sub.add_option("FILE", o.log_path, "match log to replay (legged match --log FILE)");
  sub.add_option("--domain", o.domain_id, "DDS domain of a running match to watch live (0..232)");
  add_view_serve_options(sub, o.serve);
  add_config_dir_option(sub, &o.config_dir);
  sub.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  dds::add_secure_options(sub, o.security);
}

namespace {

// Serves until Ctrl-C or SIGTERM.
void serve_until_stopped() {
  while (!dds::shutdown_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

int run_replay(const ViewOptions& o, const std::string& web_dir) {
  auto configs = load_command_configs("view", o.config_dir);
  if (!configs) return cli::fail(configs.status());
  auto records = matchlog::read_log(o.log_path);
  if (!records) return cli::fail("FILE: " + records.status().message());
  auto index = ReplayIndex::build(*records);
  if (!index) return cli::fail("FILE: " + o.log_path + ": " + index.status().message());
  records->clear();
  ReplayChannel channel(*index, configs->field);
  ViewServerOptions so;
  so.bind_address = o.serve.bind_address;
  so.port = o.serve.port;
  so.web_dir = web_dir;
  auto server = ViewServer::start(so);
  if (!server) return cli::fail(server.status());
  (*server)->add_websocket("/ws/match", &channel);
  std::fprintf(stderr, "view: replay of %s (ticks %lld..%lld) at %s (Ctrl-C to stop)\n", o.log_path.c_str(),
               static_cast<long long>(index->first_tick()), static_cast<long long>(index->last_tick()),
               (*server)->url().c_str());
  serve_until_stopped();
  return cli::kExitOk;
}

int run_live(const ViewOptions& o, const std::string& web_dir) {
  if (Status s = dds::check_domain_id(o.domain_id); !s.ok()) return cli::fail(s);
  if (Status s = dds::configure_security(o.security, o.config_dir, dds::SecurityIdentity::monitor()); !s.ok()) {
    return cli::fail(s);
  }
  LiveViewDef def{o.domain_id, o.dds_profile, o.config_dir, web_dir, o.serve};
  auto live = LiveView::start(def);
  if (!live) return cli::fail(live.status());
  std::fprintf(stderr, "view: the live match on DDS domain %d at %s (Ctrl-C to stop)\n", o.domain_id,
               (*live)->url().c_str());
  serve_until_stopped();
  return cli::kExitOk;
}

}  // namespace

int run_view(ViewOptions o) {
  dds::install_shutdown_handlers();
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  const bool live = o.domain_id != -1;
  if (live == !o.log_path.empty()) {
    return cli::fail("view: give either a log FILE to replay or --domain N to watch a running match");
  }
  const std::string web_dir = default_web_dir(executable_dir());
  return live ? run_live(o, web_dir) : run_replay(o, web_dir);
}

}  // namespace legged::launch::view
