// The options that serve the view, shared by `legged view` and
// `legged match --view`: where the server listens.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace legged::launch::view {

struct ViewServeOptions {
  std::string bind_address = "127.0.0.1";  // loopback only unless asked otherwise
  int port = 0;                            // 0: a free port, printed at start
};

inline void add_view_serve_options(CLI::App& sub, ViewServeOptions& o) {
  sub.add_option("--view-bind", o.bind_address,
                 "address the view's server listens on (default loopback only: 127.0.0.1)")
      ->capture_default_str();
  sub.add_option("--view-port", o.port, "the view's TCP port (0: a free one; the URL is printed on stderr)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
}

}  // namespace legged::launch::view
