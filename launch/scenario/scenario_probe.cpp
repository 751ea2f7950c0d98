#include "launch/scenario/scenario_probe.h"

#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "referee/app/tick_gate.h"
#include "refereePubSubTypes.h"
#include "statusPubSubTypes.h"
#include "worldPubSubTypes.h"

namespace legged::launch::scenario {

namespace msg = legged::msg;

// Samples are kept this many ticks behind the newest hold.
constexpr int64_t kKeepTicks = 64;

struct ScenarioProbe::Impl {
  std::unique_ptr<dds::DdsContext> ctx;
  dds::TopicReader<msg::GameState, msg::GameStatePubSubType> game;
  dds::TopicReader<msg::RefereeEvent, msg::RefereeEventPubSubType> events;
  dds::TopicReader<msg::WorldTruth, dds::Bounded<msg::WorldTruthPubSubType>> truth;
  dds::TopicReader<msg::WorldControl, msg::WorldControlPubSubType> control;
  dds::TopicReader<msg::RobotStatus, msg::RobotStatusPubSubType> status;
  dds::TopicWriter<msg::RefereeCommand, msg::RefereeCommandPubSubType> commands;
  std::map<uint32_t, GameState> states;          // by revision
  std::map<int64_t, uint32_t> tick_done;         // tick -> GameState revision
  std::map<int64_t, msg::WorldTruth> truths;     // by tick
  std::map<std::pair<int64_t, int>, Pose2D> beliefs;  // (tick, wire) -> belief pose
};

ScenarioProbe::ScenarioProbe(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ScenarioProbe::~ScenarioProbe() = default;

Expected<std::unique_ptr<ScenarioProbe>> ScenarioProbe::create(int domain_id, const std::string& dds_profile) {
  auto impl = std::make_unique<Impl>();
  auto ctx = dds::DdsContext::create(domain_id, dds_profile, "legged scenario");
  if (!ctx) return ctx.status();
  impl->ctx = std::move(*ctx);
  dds::DdsContext& c = *impl->ctx;
  for (Status s : {impl->game.init(c, dds::kGameState.name, dds::kGameState.reader_profile),
                   impl->events.init(c, dds::kRefereeEvent.name, dds::kRefereeEvent.reader_profile),
                   impl->truth.init(c, dds::kWorldTruth.name, dds::kWorldTruth.reader_profile),
                   impl->control.init(c, dds::kWorldControl.name, dds::kWorldControl.reader_profile),
                   impl->status.init(c, dds::kRobotStatus.name, "scenario_robot_status_reader"),
                   impl->commands.init(c, dds::kRefereeCommand.name, dds::kRefereeCommand.writer_profile)}) {
    if (!s.ok()) return s;
  }
  return std::unique_ptr<ScenarioProbe>(new ScenarioProbe(std::move(impl)));
}

bool ScenarioProbe::referee_matched() const { return impl_->commands.matched() > 0; }

void ScenarioProbe::wait(std::chrono::milliseconds timeout) {
  if (!impl_->events.wait(timeout / 2)) impl_->truth.wait(timeout / 2);
}

void ScenarioProbe::poll() {
  Impl& m = *impl_;
  m.events.take_all([&](const msg::RefereeEvent& e) {
    const std::optional<RefereeEventType> type = referee_event_type_from_name(e.type().to_string());
    if (!type) return;  // not a RefereeEventType: no event of this referee
    if (*type == RefereeEventType::kHeld) {
      if (e.tick() > held_) held_ = e.tick();
      return;
    }
    SeenEvent s;
    s.tick = e.tick();
    s.command_id = e.command_id();
    s.type = *type;
    s.accepted = e.accepted();
    s.detail = e.detail();
    for (auto id : e.robot_ids()) s.robots.push_back(id);
    std::string key = std::to_string(s.tick) + "|" + s.command_id + "|" + referee_event_type_name(s.type) + "|" + s.detail + "|";
    for (int r : s.robots) key += std::to_string(r) + ",";
    if (event_keys_.insert(key).second) events_.push_back(std::move(s));
  });
  m.game.take_all([&](const msg::GameState& g) {
    GameState s;
    if (from_msg(g, &s)) m.states[s.revision] = s;
  });
  m.control.take_all([&](const msg::WorldControl& c) {
    if (c.type() == msg::CONTROL_TICK_DONE) m.tick_done[c.tick()] = c.game_revision();
  });
  m.truth.take_all([&](const msg::WorldTruth& t) { m.truths[t.tick()] = t; });
  m.status.take_all([&](const msg::RobotStatus& s) {
    m.beliefs[{s.tick(), s.robot_id()}] =
        Pose2D{s.belief_pose().x_m(), s.belief_pose().y_m(), s.belief_pose().heading_rad()};
  });
  // Older than what any later snapshot can ask for.
  const int64_t keep_from = held_ - kKeepTicks;
  m.tick_done.erase(m.tick_done.begin(), m.tick_done.lower_bound(keep_from));
  m.truths.erase(m.truths.begin(), m.truths.lower_bound(keep_from));
  m.beliefs.erase(m.beliefs.begin(), m.beliefs.lower_bound({keep_from, 0}));
  while (m.states.size() > 256) m.states.erase(m.states.begin());
}

bool ScenarioProbe::send(const Action& a) {
  msg::RefereeCommand c;
  c.command_id(a.id.substr(0, 64));
  c.verb(a.verb.substr(0, 32));
  for (const std::string& s : a.args) c.args().push_back(s.substr(0, 64));
  c.reason(a.reason.substr(0, 128));
  return impl_->commands.write(c);
}

bool ScenarioProbe::gate(int64_t tick) {
  msg::RefereeCommand c;
  c.command_id("scenario/gate/" + std::to_string(tick));
  c.verb(referee::kGateVerb);
  c.args().push_back(std::to_string(tick));
  return impl_->commands.write(c);
}

std::optional<Pose2D> ScenarioProbe::belief(RobotId id, int64_t tick) const {
  auto it = impl_->beliefs.find({tick, id.wire()});
  if (it == impl_->beliefs.end()) return std::nullopt;
  return it->second;
}

bool ScenarioProbe::snapshot(int64_t tick, Snapshot* out) {
  Impl& m = *impl_;
  if (held_ < tick) return false;
  auto done = m.tick_done.find(tick);
  if (done == m.tick_done.end()) return false;
  auto state = m.states.find(done->second);
  if (state == m.states.end()) return false;
  auto truth = m.truths.find(tick + 1);
  if (truth == m.truths.end()) return false;
  const msg::WorldTruth& t = truth->second;
  out->tick = tick;
  out->game = state->second;
  out->ball_m = Vec2{t.ball_x_m(), t.ball_y_m()};
  out->ball_in_goal.reset();
  if (t.ball_in_goal() == msg::GOAL_YELLOW) out->ball_in_goal = GoalColour::kYellow;
  if (t.ball_in_goal() == msg::GOAL_BLUE) out->ball_in_goal = GoalColour::kBlue;
  for (const msg::RobotTruth& r : t.robots()) {
    if (r.robot_id() < kMaxRobots) {
      out->robots[r.robot_id()] = Pose2D{r.pose().x_m(), r.pose().y_m(), r.pose().heading_rad()};
    }
  }
  out->events = &events_;
  return true;
}

}  // namespace legged::launch::scenario
