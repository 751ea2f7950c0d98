#include "common/dds/shutdown.h"

#include <atomic>
#include <csignal>

namespace legged::dds {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
}  // namespace

void install_shutdown_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool shutdown_requested() { return g_stop.load(); }
void request_shutdown() { g_stop.store(true); }

}  // namespace legged::dds
