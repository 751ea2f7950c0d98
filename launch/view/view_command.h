// `legged view`: serve the match view in the browser.
//   legged view --domain N   the live match running on DDS domain N
//   legged view FILE         replay a match log (.jsonl or .mcap)
// The page is at the printed URL (stderr); the command serves it until
// Ctrl-C or SIGTERM. Bad input (neither or both of FILE and --domain, an
// unreadable log, a port in use) is "error: <where>: <what>", exit 2.
#pragma once

#include <string>

#include "common/dds/security_settings.h"
#include "launch/view/view_options.h"

namespace CLI {
class App;
}

namespace legged::launch::view {

struct ViewOptions {
  std::string log_path;   // replay
  int domain_id = -1;     // live
  ViewServeOptions serve;
  std::string config_dir;
  std::string dds_profile;
  dds::SecureOptions security;  // live: --secure, --keys-dir; reads as identity "monitor"
};

void add_view_options(CLI::App& sub, ViewOptions& o);
int run_view(ViewOptions o);

}  // namespace legged::launch::view
