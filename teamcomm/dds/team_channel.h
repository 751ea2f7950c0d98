// A robot's team message link over DDS (docs/teamcomm.md): the writer and
// the reader on its own team's topic (common/dds/topics.h), the mailbox
// that decides what is accepted and delivered (teamcomm/team_mailbox.h),
// the bounded wait for teammates' due reports, and the rate-limited log of
// refused samples.
//
// REQUIRES: publish_if_due is never called from the on_data callback: DDS
//           hands a participant its own samples synchronously, in the
//           writing thread, so a write from inside the team reader's
//           callback would re-enter it. The callback should take_reports()
//           and wake whoever runs cycles.
// Thread safe: every method locks the channel's own mutex, never across a
// DDS write (the looped-back sample re-enters take_reports()).
// PROVIDES:
//   - take_reports(): every arrived sample converted and checked
//     (teamcomm/dds/team_msg.h), then offered to the mailbox; a refused one
//     is counted and logged once per cause (teamcomm/refusal_log.h); the
//     robot's own samples (DDS hands a participant its own) are dropped;
//   - ready_for(tick, active): whether the cycle of `tick` may run, i.e.
//     no active, non-silent teammate's due report is missing; the first
//     refusal starts the wait for that tick;
//   - give_up_if_overdue(now): after wait_ms of waiting, the missing
//     teammates are marked silent (logged) and the cycle may run;
//   - deliver(tick) for RobotInputs::teammates (recorded in the digest);
//   - publish_if_due(last_cycled_tick, tick, report): the send rule;
//   - whole_team_matched(): whether this robot's writer and reader have
//     each matched the whole team's (its own included: DDS matches a
//     participant's endpoints with each other), i.e. discovery, and with
//     DDS-Security the authentication, of every teammate is done;
//   - stats_json() for the robot's timing JSON.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/dds/dds_context.h"
#include "teamPubSubTypes.h"
#include "teamcomm/delivery_digest.h"
#include "teamcomm/refusal_log.h"
#include "teamcomm/team_mailbox.h"

namespace legged::teamcomm {

struct TeamChannelStats {
  int64_t sent = 0;              // reports published
  int64_t accepted = 0;          // teammates' reports taken into the mailbox
  int64_t waits = 0;             // cycles that had to wait for a due report
  int64_t gave_up = 0;           // waits that ended by the wall-clock bound
};

class TeamChannel {
 public:
  using Clock = std::chrono::steady_clock;

  TeamChannel(RobotId owner, const MailboxPolicy& policy, std::chrono::milliseconds wait);
  TeamChannel(const TeamChannel&) = delete;
  TeamChannel& operator=(const TeamChannel&) = delete;

  Status init(dds::DdsContext& ctx);
  void set_on_data(dds::DdsContext& ctx, std::function<void()> on_data) { reader_.set_on_data(ctx, std::move(on_data)); }
  void close_callbacks() { reader_.close_callbacks(); }

  void take_reports();
  bool ready_for(int64_t tick, const std::array<bool, kPlayersPerTeam>& active, Clock::time_point now);
  bool give_up_if_overdue(Clock::time_point now);
  bool waiting() const;
  std::vector<TeamReport> deliver(int64_t tick);
  bool publish_if_due(int64_t last_cycled_tick, int64_t tick, TeamReport report);
  bool whole_team_matched() const;

  // {"sent":..,"accepted":..,"refused":{cause:count},"waits":..,"gave_up":..,
  //  "delivered_reports":..,"delivery_digest":"<hex>",
  //  "delivery_checkpoints":{"<tick>":"<hex>",..}}
  std::string stats_json() const;

 private:
  RobotId owner_;
  TeamMailbox mailbox_;
  std::chrono::milliseconds wait_;
  dds::TopicWriter<legged::msg::TeamMessage, legged::msg::TeamMessagePubSubType> writer_;
  dds::TopicReader<legged::msg::TeamMessage, legged::msg::TeamMessagePubSubType> reader_;
  mutable std::mutex mu_;  // guards everything below
  RefusalLog refused_;
  DeliveryDigest digest_;
  TeamChannelStats stats_;
  int64_t waiting_tick_ = -1;           // the tick whose cycle waits, or -1
  std::array<bool, kPlayersPerTeam> waiting_active_{};  // the GameState's active flags of that tick
  Clock::time_point wait_since_{};
};

}  // namespace legged::teamcomm
