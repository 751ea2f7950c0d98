// The robots' RobotStatus for the referee's match log: a best-effort DDS
// reader (profile "robot_status_reader") whose callback, in DDS's receive
// thread, keeps each robot's newest status; the referee's own thread hands
// them to its MatchRecord once per decided tick (drain_into). The referee
// subscribes only when it logs. The callback never waits on the referee
// and the referee never waits on it (one short lock); what it holds never
// enters a decision, so a match is the same with and without it.
//
// Header-only: the referee node is its one user.
// Ownership: the reader belongs to the DdsContext given to init(), which
// must outlive this; no callback runs once this is destroyed.
#pragma once

#include <array>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "common/core/robot_id.h"
#include "common/core/status.h"
#include "common/dds/dds_context.h"
#include "common/dds/topics.h"
#include "referee/app/match_record.h"
#include "status.h"
#include "statusPubSubTypes.h"

namespace legged::referee {

class RobotStatusFeed {
 public:
  Status init(dds::DdsContext& ctx) {
    if (Status s = reader_.init(ctx, dds::kRobotStatus.name, dds::kRobotStatus.reader_profile); !s.ok()) return s;
    reader_.set_on_data(ctx, [this] {
      // Take first, then lock (dds_context.h: the reader's lock order).
      const std::vector<legged::msg::RobotStatus> samples = reader_.take_samples();
      std::lock_guard<std::mutex> lock(mu_);
      for (const legged::msg::RobotStatus& s : samples) {
        if (s.robot_id() >= kMaxRobots) continue;
        auto& newest = newest_[s.robot_id()];
        if (!newest || s.tick() > newest->tick()) newest = s;
      }
    });
    return Status::Ok();
  }

  // Gives `record` every robot's newest status that came since the last
  // call. Call from the thread that owns `record`.
  void drain_into(MatchRecord& record) {
    std::array<std::optional<legged::msg::RobotStatus>, kMaxRobots> came;
    {
      std::lock_guard<std::mutex> lock(mu_);
      came = std::move(newest_);
      newest_ = {};
    }
    for (const auto& s : came) {
      if (s) record.on_robot_status(*s);
    }
  }

 private:
  std::mutex mu_;
  std::array<std::optional<legged::msg::RobotStatus>, kMaxRobots> newest_;  // guarded by mu_
  dds::TopicReader<legged::msg::RobotStatus, legged::msg::RobotStatusPubSubType> reader_;  // last: closed first
};

}  // namespace legged::referee
