#include "teamcomm/dds/team_channel.h"

#include <cstdio>
#include <sstream>

#include "common/dds/topics.h"
#include "teamcomm/dds/team_msg.h"

namespace legged::teamcomm {

TeamChannel::TeamChannel(RobotId owner, const MailboxPolicy& policy, std::chrono::milliseconds wait)
    : owner_(owner), mailbox_(owner, policy), wait_(wait) {}

Status TeamChannel::init(dds::DdsContext& ctx) {
  const std::string topic = dds::team_message_topic(owner_.team);
  if (Status s = writer_.init(ctx, topic, dds::kTeamMessageWriterProfile); !s.ok()) return s;
  return reader_.init(ctx, topic, dds::kTeamMessageReaderProfile);
}

bool TeamChannel::whole_team_matched() const {
  return writer_.matched() >= kPlayersPerTeam && reader_.matched() >= kPlayersPerTeam;
}

void TeamChannel::take_reports() {
  const std::vector<legged::msg::TeamMessage> samples = reader_.take_samples();  // before mu_: take_all's lock order
  std::lock_guard<std::mutex> lock(mu_);
  for (const legged::msg::TeamMessage& m : samples) {
    if (m.robot_id() == owner_.wire()) continue;  // our own sample, looped back by DDS
    TeamReport r;
    MessageFault fault;
    Refusal refusal = Refusal::kNone;
    const char* field = nullptr;
    if (from_team_message(m, &r, &fault)) {
      if (mailbox_.accept(r, &refusal, &field)) {
        ++stats_.accepted;
        continue;
      }
      fault = MessageFault{refusal_name(refusal), "robot " + r.sender.name() + " at tick " + std::to_string(r.tick) +
                                                      (field ? std::string(", field ") + field : std::string())};
    }
    if (refused_.note(fault.cause)) {
      std::fprintf(stderr, "error: TeamMessage on %s for %s: %s (%s); ignored (%lld so far)\n",
                   dds::team_message_topic(owner_.team).c_str(), owner_.name().c_str(), fault.cause.c_str(),
                   fault.detail.c_str(), static_cast<long long>(refused_.count(fault.cause)));
    }
  }
}

bool TeamChannel::ready_for(int64_t tick, const std::array<bool, kPlayersPerTeam>& active, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (mailbox_.missing(tick, active).empty()) {
    waiting_tick_ = -1;
    return true;
  }
  if (waiting_tick_ != tick) {
    waiting_tick_ = tick;
    waiting_active_ = active;
    wait_since_ = now;
    ++stats_.waits;
  }
  return false;
}

bool TeamChannel::waiting() const {
  std::lock_guard<std::mutex> lock(mu_);
  return waiting_tick_ >= 0;
}

bool TeamChannel::give_up_if_overdue(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mu_);
  if (waiting_tick_ < 0 || now < wait_since_ + wait_) return false;
  for (int player : mailbox_.missing(waiting_tick_, waiting_active_)) {
    mailbox_.mark_silent(player);
    std::fprintf(stderr,
                 "robot %s: tick %lld: no team report from %s within %lld ms; not waited for until it reports "
                 "again\n",
                 owner_.name().c_str(), static_cast<long long>(waiting_tick_),
                 RobotId{owner_.team, player}.name().c_str(), static_cast<long long>(wait_.count()));
  }
  ++stats_.gave_up;
  waiting_tick_ = -1;
  return true;
}

std::vector<TeamReport> TeamChannel::deliver(int64_t tick) {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<TeamReport> out = mailbox_.deliver(tick);
  digest_.add(tick, out);
  return out;
}

bool TeamChannel::publish_if_due(int64_t last_cycled_tick, int64_t tick, TeamReport report) {
  // mailbox_.policy() never changes: no lock needed to read it.
  if (!should_send(last_cycled_tick, tick, owner_.player, mailbox_.policy().send_every_ticks)) return false;
  report.sender = owner_;
  report.tick = tick;
  legged::msg::TeamMessage m;
  to_team_message(report, &m);
  if (!writer_.write(m)) {
    std::fprintf(stderr, "robot %s: tick %lld: cannot publish TeamMessage\n", owner_.name().c_str(),
                 static_cast<long long>(tick));
    return false;
  }
  std::lock_guard<std::mutex> lock(mu_);
  ++stats_.sent;
  return true;
}

std::string TeamChannel::stats_json() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::ostringstream o;
  o << "{\"sent\": " << stats_.sent << ", \"accepted\": " << stats_.accepted << ", \"refused\": {";
  bool first = true;
  for (const auto& [cause, n] : refused_.counts()) {
    o << (first ? "" : ", ") << '"' << cause << "\": " << n;
    first = false;
  }
  o << "}, \"waits\": " << stats_.waits << ", \"gave_up\": " << stats_.gave_up
    << ", \"delivered_reports\": " << digest_.reports() << ", \"delivery_digest\": \"" << digest_.hex()
    << "\", \"delivery_checkpoints\": {";
  first = true;
  for (const auto& [tick, value] : digest_.checkpoints()) {
    o << (first ? "" : ", ") << '"' << tick << "\": \"" << DeliveryDigest::hex(value) << '"';
    first = false;
  }
  o << "}}";
  return o.str();
}

}  // namespace legged::teamcomm
