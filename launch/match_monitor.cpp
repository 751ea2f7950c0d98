#include "launch/match_monitor.h"

#include <unistd.h>

#include <cstdio>

#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "launch/progress_line.h"

namespace legged::launch {

using Clock = std::chrono::steady_clock;

struct MatchMonitor::Impl {
  std::unique_ptr<dds::DdsContext> ctx;
  dds::TopicReader<legged::msg::GameState, legged::msg::GameStatePubSubType> reader;
  bool ok = false;
  bool show = true;
  bool tty = false;
  bool drew = false;
  std::string home, away;
  Clock::time_point last_draw{};
  Clock::time_point rate_t0 = Clock::now();
  int64_t rate_tick0 = 0;
  double ticks_per_s = 0.0;
};

MatchMonitor::MatchMonitor(int domain_id, const std::string& dds_profile, std::string home_display,
                           std::string away_display, double /*total_play_s*/, bool show)
    : impl_(std::make_unique<Impl>()) {
  impl_->show = show;
  impl_->tty = isatty(STDERR_FILENO) == 1;
  impl_->home = std::move(home_display);
  impl_->away = std::move(away_display);
  auto ctx = dds::DdsContext::create(domain_id, dds_profile, "legged launcher");
  if (!ctx) {
    std::fprintf(stderr, "match: no progress line (%s)\n", ctx.status().message().c_str());
    return;
  }
  impl_->ctx = std::move(*ctx);
  impl_->ok = impl_->reader.init(*impl_->ctx, dds::kGameState.name, dds::kGameState.reader_profile).ok();
}

MatchMonitor::~MatchMonitor() = default;

void MatchMonitor::poll() {
  if (!impl_->ok) return;
  impl_->reader.take_all([&](const legged::msg::GameState& m) {
    GameState g;
    if (from_msg(m, &g) && g.tick >= latest_.tick) latest_ = g;
  });
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - impl_->rate_t0).count();
  if (dt >= 1.0) {
    impl_->ticks_per_s = (latest_.tick - impl_->rate_tick0) / dt;
    impl_->rate_t0 = now;
    impl_->rate_tick0 = latest_.tick;
  }
  if (!impl_->show || latest_.tick < 0) return;
  const auto period = impl_->tty ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
  if (now - impl_->last_draw < period) return;
  impl_->last_draw = now;
  const std::string line = format_progress({latest_, impl_->home, impl_->away, impl_->ticks_per_s});
  if (impl_->tty) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  impl_->drew = true;
}

void MatchMonitor::finish_line() {
  if (impl_->tty && impl_->drew) std::fprintf(stderr, "\n");
}

}  // namespace legged::launch
