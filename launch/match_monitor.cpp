#include "launch/match_monitor.h"

#include <unistd.h>

#include <cstdio>

#include "common/core/referee_event_type.h"
#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "launch/progress_line.h"
#include "refereePubSubTypes.h"

namespace legged::launch {

using Clock = std::chrono::steady_clock;

struct MatchMonitor::Impl {
  std::unique_ptr<dds::DdsContext> ctx;
  dds::TopicReader<legged::msg::GameState, legged::msg::GameStatePubSubType> reader;
  dds::TopicReader<legged::msg::RefereeEvent, legged::msg::RefereeEventPubSubType> events;
  dds::TopicWriter<legged::msg::RefereeCommand, legged::msg::RefereeCommandPubSubType> commands;
  bool ok = false;
  bool events_ok = false;
  bool commands_ok = false;
  bool show = true;
  bool tty = false;
  bool drew = false;
  bool line_open = false;  // a tty progress line without its newline yet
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
    std::fprintf(stderr, "match: no progress line and no monitor record (%s)\n", ctx.status().message().c_str());
    return;
  }
  impl_->ctx = std::move(*ctx);
  impl_->ok = impl_->reader.init(*impl_->ctx, dds::kGameState.name, dds::kGameState.reader_profile).ok();
  impl_->events_ok =
      impl_->events.init(*impl_->ctx, dds::kRefereeEvent.name, dds::kRefereeEvent.reader_profile).ok();
  impl_->commands_ok =
      impl_->commands.init(*impl_->ctx, dds::kRefereeCommand.name, dds::kRefereeCommand.writer_profile).ok();
}

MatchMonitor::~MatchMonitor() = default;

bool MatchMonitor::send_command(const std::string& command_id, const std::string& verb,
                                const std::vector<std::string>& args, const std::string& reason) {
  if (!impl_->commands_ok || impl_->commands.matched() == 0) return false;
  legged::msg::RefereeCommand c;
  c.command_id(command_id.substr(0, 64));
  c.verb(verb.substr(0, 32));
  for (const std::string& a : args) c.args().push_back(a.substr(0, 64));
  c.reason(reason.substr(0, 128));
  return impl_->commands.write(c);
}

void MatchMonitor::note(const std::string& line) {
  if (impl_->line_open) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  impl_->line_open = false;
  if (impl_->tty) impl_->last_draw = Clock::time_point{};  // redraw the progress line at the next poll
}

void MatchMonitor::poll() {
  if (impl_->events_ok) {
    impl_->events.take_all([&](const legged::msg::RefereeEvent& m) {
      const std::optional<RefereeEventType> type = referee_event_type_from_name(m.type().to_string());
      if (!type) {
        if (unknown_types_.insert(m.type().to_string()).second) {
          note("monitor: ignoring referee events of unknown type \"" + m.type().to_string() + "\"");
        }
        return;
      }
      if (*type == RefereeEventType::kHeld) return;  // a gated referee's marker, no decision
      SeenEvent e;
      e.tick = m.tick();
      e.command_id = m.command_id();
      e.type = *type;
      e.accepted = m.accepted();
      e.detail = m.detail();
      for (auto id : m.robot_ids()) e.robots.push_back(id);
      std::string key = std::to_string(e.tick) + "|" + e.command_id + "|" + referee_event_type_name(e.type) + "|" +
                        (e.accepted ? "1" : "0") + "|" + e.detail + "|";
      for (int r : e.robots) key += std::to_string(r) + ",";
      if (event_keys_.insert(key).second) events_.push_back(std::move(e));
    });
  }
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
    impl_->line_open = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  impl_->drew = true;
}

void MatchMonitor::finish_line() {
  if (impl_->tty && impl_->line_open) std::fprintf(stderr, "\n");
  impl_->line_open = false;
}

}  // namespace legged::launch
