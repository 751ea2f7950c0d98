#include "engine/in_process_match.h"

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "common/dds/game_msg.h"
#include "engine/robot_cycle.h"
#include "game.h"
#include "referee/app/game_state_publisher.h"
#include "referee/app/match_record.h"
#include "referee/app/referee_msg.h"
#include "referee/app/referee_tick.h"
#include "robot/app/robot_msg.h"
#include "sensor.h"
#include "status.h"
#include "team.h"
#include "teamcomm/dds/team_msg.h"
#include "teamcomm/team_mailbox.h"
#include "world.h"
#include "worldsim/app/msg_convert.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/camera/world_scene.h"
#include "worldsim/journal/tick_inputs.h"

namespace legged::engine {

namespace msg = legged::msg;

namespace {

// The referee's samples of one tick, handed straight to the world and the
// robots: the controls in seq order, every GameState by its revision.
class CollectingSink : public referee::DecisionSink {
 public:
  bool write(const msg::GameState& m) override {
    GameState g;
    if (!from_msg(m, &g)) return false;
    games_[g.revision] = g;
    return true;
  }
  bool write(const msg::WorldControl& m) override {
    controls_.push_back(m);
    return true;
  }

  // The controls written since the last call, in the order written.
  std::vector<worldsim::ControlInput> take_controls() {
    std::vector<worldsim::ControlInput> out;
    out.reserve(controls_.size());
    for (const msg::WorldControl& c : controls_) out.push_back(worldsim::control_input_of(c));
    controls_.clear();
    return out;
  }

  const GameState* game(uint32_t revision) const {
    const auto it = games_.find(revision);
    return it == games_.end() ? nullptr : &it->second;
  }

 private:
  std::vector<msg::WorldControl> controls_;
  std::map<uint32_t, GameState> games_;
};

referee::MatchRecordDef record_def(const MatchDef& d) {
  referee::MatchRecordDef o;
  o.home = d.home;
  o.away = d.away;
  o.seed = d.seed;
  o.camera_mode = d.camera == worldsim::CameraMode::kImage ? "image" : "blobs";
  o.result_path = d.result_path;
  o.log_path = d.log_path;
  return o;
}

worldsim::WorldDef world_def(const MatchDef& d) {
  worldsim::PhysicsDef physics;
  physics.legs_move_bodies = d.legs;
  return worldsim::WorldDef{d.field, d.robot, physics, d.seed};
}

int team_index(RobotId id) { return id.team == TeamColour::kRed ? 0 : 1; }

}  // namespace

struct InProcessMatch::State {
  explicit State(MatchDef d)
      : def(std::move(d)),
        world(world_def(def)),
        renderer(world, def.camera, def.image_camera),
        record(record_def(def), def.rules),
        referee(def.rules, def.field, def.home, def.away, sink, record) {
    for (int w = 0; w < kMaxRobots; ++w) {
      const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(w));
      const TeamConfig& team = def.teams[team_index(id)];
      brains[w] = std::make_unique<robot::RobotBrain>(id, team, def.robot, def.field, def.robot_distance, def.seed);
      if (def.colour_table) brains[w]->set_colour_table(def.colour_table);
      if (def.teamcomm[team_index(id)]) {
        mailboxes[w].emplace(id, teamcomm::MailboxPolicy::from(team.teamcomm, def.field));
      }
    }
  }

  // The reports robot `w` makes at tick t go to its teammates, through the
  // wire's TeamMessage, when its send rule says so (teamcomm/dds/team_channel.cpp).
  void send_report(int w, int64_t t, teamcomm::TeamReport report) {
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(w));
    if (!mailboxes[w]) return;
    if (!teamcomm::should_send(last_cycled[w], t, id.player, mailboxes[w]->policy().send_every_ticks)) return;
    report.sender = id;
    report.tick = t;
    msg::TeamMessage m;
    teamcomm::to_team_message(report, &m);
    for (int mate = 0; mate < kMaxRobots; ++mate) {
      if (mate == w || !mailboxes[mate] || team_index(*RobotId::from_wire(static_cast<uint32_t>(mate))) != team_index(id)) {
        continue;
      }
      teamcomm::TeamReport r;
      teamcomm::MessageFault fault;
      if (!teamcomm::from_team_message(m, &r, &fault) || !mailboxes[mate]->accept(r)) ++refused_reports[mate];
    }
  }

  MatchDef def;
  worldsim::World world;
  worldsim::SensorFrameRenderer renderer;
  worldsim::LoopState loop;
  CollectingSink sink;
  referee::MatchRecord record;
  referee::RefereeTick referee;
  std::array<std::unique_ptr<robot::RobotBrain>, kMaxRobots> brains;
  std::array<std::optional<teamcomm::TeamMailbox>, kMaxRobots> mailboxes;
  std::array<int64_t, kMaxRobots> last_cycled{{-1, -1, -1, -1, -1, -1}};
  std::array<int64_t, kMaxRobots> refused_reports{};
};

InProcessMatch::InProcessMatch(MatchDef def) : s_(std::make_unique<State>(std::move(def))) {}
InProcessMatch::~InProcessMatch() = default;

Expected<MatchSummary> InProcessMatch::run(const TickObserver& observer, const OrderSource& orders) {
  State& s = *s_;
  if (Status st = s.record.open_log(); !st.ok()) return st;
  // The prelude: the referee's first GameState and TICK_DONE(-1), applied
  // before tick 0.
  s.referee.start();
  worldsim::TickInputs prelude;
  prelude.tick = -1;
  prelude.controls = s.sink.take_controls();
  worldsim::apply_tick(prelude, &s.world, &s.loop);

  msg::WorldTruth truth;
  std::array<msg::SensorFrame, kMaxRobots> frames;
  std::array<robot::RobotTickResult, kMaxRobots> cycles;
  MatchSummary summary;
  while (!s.loop.ended && !s.referee.core().finished()) {
    const int64_t t = s.world.tick();
    worldsim::fill_world_truth(s.world, s.loop.presence.answered, s.loop.controls_applied, s.loop.game_revision,
                               &truth);
    bool valid = true;
    const referee::TruthView view = referee::to_truth_view(truth, &valid);
    if (!valid) return Status::Error("in-process match: tick " + std::to_string(t) + ": WorldTruth is malformed");

    // The robots' cycles of t: on SensorFrame(t), which names the GameState
    // of the last TICK_DONE applied (t - 1's), so they do not wait for the
    // referee's decision of t.
    const worldsim::Scene scene = worldsim::scene_of(s.world);
    worldsim::TickInputs inputs;
    inputs.tick = t;
    std::array<bool, kMaxRobots> got{};
    for (int w = 0; w < kMaxRobots; ++w) {
      s.renderer.fill(scene, w, s.loop.game_revision, &frames[w]);
      const GameState* game = s.sink.game(frames[w].game_revision());
      if (!game) {
        return Status::Error("in-process match: tick " + std::to_string(t) + ": no GameState revision " +
                             std::to_string(frames[w].game_revision()));
      }
      std::vector<teamcomm::TeamReport> teammates;
      if (s.mailboxes[w]) teammates = s.mailboxes[w]->deliver(t);
      if (Status st = cycle_robot(*RobotId::from_wire(static_cast<uint32_t>(w)), *s.brains[w], frames[w], *game,
                                  std::move(teammates), &cycles[w], &inputs.commands[w]);
          !st.ok()) {
        return Status::Error("in-process match: tick " + std::to_string(t) + ": " + st.message());
      }
      got[w] = true;
    }
    // Reports made at t are delivered from t + 1 on (strictly earlier
    // ticks only: team_mailbox.h), whatever order they are sent in.
    for (int w = 0; w < kMaxRobots; ++w) {
      s.send_report(w, t, cycles[w].outputs.team_report);
      s.last_cycled[w] = t;
    }
    // The log's robot beliefs: each robot's RobotStatus(t), as the robot
    // process publishes it (its cycle time is wall time: none here).
    if (!s.def.log_path.empty()) {
      for (int w = 0; w < kMaxRobots; ++w) {
        msg::RobotStatus status;
        robot::to_robot_status(*RobotId::from_wire(static_cast<uint32_t>(w)), t, cycles[w].outputs, 0, &status);
        s.record.on_robot_status(status);
      }
    }

    std::vector<referee::RefereeOrder> taken;
    if (orders) {
      OrderView ov;
      ov.tick = t;
      ov.referee = &s.referee.core();
      ov.game = s.sink.game(s.referee.publisher().revision());
      ov.world = &s.world;
      ov.truth = &truth;
      for (int w = 0; w < kMaxRobots; ++w) ov.outputs[w] = &cycles[w].outputs;
      taken = orders(ov);
    }
    const referee::RefereeStep step = s.referee.rule(view, taken);
    s.referee.publish(truth, view, step);
    summary.ticks = t + 1;

    if (observer) {
      TickView v;
      v.tick = t;
      v.world = &s.world;
      v.step = &step;
      v.referee = &s.referee.core();
      for (int w = 0; w < kMaxRobots; ++w) {
        v.inputs[w] = &cycles[w].inputs;
        v.outputs[w] = &cycles[w].outputs;
        v.brains[w] = s.brains[w].get();
      }
      observer(v);
    }
    inputs.controls = s.sink.take_controls();
    inputs.presence = worldsim::next_presence(s.loop.presence, got, kMaxRobots);
    worldsim::apply_tick(inputs, &s.world, &s.loop);
  }
  summary.finished = s.referee.core().finished();
  const GameState& g = s.referee.core().state();
  summary.score = {g.teams[0].score, g.teams[1].score};
  summary.truth_hash = s.record.truth_hash();
  summary.refused_reports = s.refused_reports;
  if (Status st = s.record.write_result(s.referee.core(), summary.finished); !st.ok()) return st;
  if (Status st = s.record.close_log(); !st.ok()) return st;
  return summary;
}

}  // namespace legged::engine
