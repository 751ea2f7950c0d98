#include "launch/eval/match_eval.h"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/core/rng.h"
#include "launch/sim/brain_world_bridge.h"
#include "robot/core/robot_brain.h"
#include "teamcomm/team_mailbox.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/world_scene.h"
#include "worldsim/physics/world.h"

namespace legged::launch::eval {
namespace {

referee::TruthView truth_of(const worldsim::World& world) {
  referee::TruthView v;
  v.tick = world.tick();
  v.ball_m = world.ball().position_m;
  v.ball_in_goal = world.ball_in_goal();
  for (int w = 0; w < kMaxRobots; ++w) {
    const worldsim::RobotState& r = world.robot(w);
    v.robots[w].pose = r.pose;
    v.robots[w].active = r.active;
    v.robots[w].answered = true;
  }
  v.state_hash = world.state_hash();
  return v;
}

// Applies the referee's requests to the world, as worldsim's node does.
void apply(const std::vector<referee::ControlRequest>& controls, worldsim::World* world) {
  using referee::ControlKind;
  for (const referee::ControlRequest& c : controls) {
    switch (c.kind) {
      case ControlKind::kPlaceRobot: world->place_robot(c.robot_wire_id, c.pose); break;
      case ControlKind::kPlaceBall: world->place_ball(c.pose.position()); break;
      case ControlKind::kPause: world->set_paused(true); break;
      case ControlKind::kResume: world->set_paused(false); break;
      case ControlKind::kSetActive: world->set_active(c.robot_wire_id, c.active); break;
      case ControlKind::kEnd: break;
    }
  }
}

// The side (0 home/red, 1 away/blue) of the robot nearest the ball, if close.
std::optional<int> possessing_side(const worldsim::World& world) {
  const Vec2 ball = world.ball().position_m;
  double best = kPossessionRangeM;
  std::optional<int> side;
  for (int w = 0; w < kMaxRobots; ++w) {
    const worldsim::RobotState& r = world.robot(w);
    if (!r.active) continue;
    const double d = (r.pose.position() - ball).norm();
    if (d < best) {
      best = d;
      side = w / kPlayersPerTeam;
    }
  }
  return side;
}

// Whether the camera shows the ball: an orange blob with pixels (the blob
// camera draws orange for the ball only).
bool ball_in_view(const BlobList& blobs) {
  return std::any_of(blobs.begin(), blobs.end(),
                     [](const Blob& b) { return b.colour == ColourClass::kOrange && b.pixel_count > 0; });
}

}  // namespace

uint64_t match_seed(uint64_t base, int index) {
  RngStream rng(base, 5000 + static_cast<uint64_t>(index));
  return rng.next_u64();
}

MatchEvalSetup swapped_sides(MatchEvalSetup setup) {
  std::swap(setup.home, setup.away);
  std::swap(setup.teamcomm_home, setup.teamcomm_away);
  return setup;
}

MatchOutcome swapped_sides(MatchOutcome o) {
  std::swap(o.home, o.away);
  return o;
}

MatchOutcome play_match(const MatchEvalSetup& setup, const MatchProgress& progress, const MatchEvents& events) {
  worldsim::World world(sim::evaluation_world(setup.field, setup.robot, setup.seed));
  const worldsim::BlobCamera camera(setup.field, setup.robot);
  referee::RefereeCore ref(setup.rules, setup.field, setup.home.name, setup.away.name);

  std::array<std::unique_ptr<robot::RobotBrain>, kMaxRobots> brains;
  std::array<std::unique_ptr<teamcomm::TeamMailbox>, kMaxRobots> mailboxes;
  std::array<bool, kMaxRobots> comm{};
  for (int w = 0; w < kMaxRobots; ++w) {
    const RobotId id = *RobotId::from_wire(w);
    TeamConfig team = id.team == TeamColour::kRed ? setup.home : setup.away;
    team.walk.motion = WalkMotion::kPWalk;  // the real walk: bodies move by their legs
    brains[w] = std::make_unique<robot::RobotBrain>(id, team, setup.robot, setup.field, setup.seed);
    comm[w] = id.team == TeamColour::kRed ? setup.teamcomm_home : setup.teamcomm_away;
    if (comm[w]) {
      mailboxes[w] =
          std::make_unique<teamcomm::TeamMailbox>(id, teamcomm::MailboxPolicy::from(team.teamcomm, setup.field));
    }
  }

  MatchOutcome out;
  std::array<int64_t, 2> possession{};
  int64_t clock_ticks = 0;
  std::array<worldsim::RobotCommand, kMaxRobots> commands{};
  while (!ref.finished()) {
    const referee::RefereeStep step = ref.step(truth_of(world));
    apply(step.controls, &world);
    for (const referee::GameEvent& e : step.events) {
      if (events) events(e);
      if (!e.team) continue;
      SideOutcome& side = *e.team == TeamColour::kRed ? out.home : out.away;
      if (e.type == "penalized") ++side.penalties;
      if (e.type == "goal") ++side.goals_by_half[step.state.half == 1 ? 0 : 1];
    }
    const GameState& game = step.state;
    const int64_t tick = world.tick();
    const worldsim::Scene scene = worldsim::scene_of(world);
    std::array<teamcomm::TeamReport, kMaxRobots> reports;
    for (int w = 0; w < kMaxRobots; ++w) {
      robot::RobotInputs in = sim::robot_inputs(world, camera, scene, w, game);
      if (comm[w]) in.teammates = mailboxes[w]->deliver(tick);
      const robot::RobotOutputs o = brains[w]->step(in);
      commands[w] = sim::body_command(o);
      reports[w] = o.team_report;
      SideOutcome& side = w < kPlayersPerTeam ? out.home : out.away;
      ++side.skills[o.skill];
      if (ball_in_view(brains[w]->last_blobs())) {
        ++side.ball_in_view_ticks;
        if (!brains[w]->last_percepts().ball.seen) ++side.ball_unseen_ticks;
      }
    }
    // Post this tick's reports (usable by teammates from the next tick).
    for (int w = 0; w < kMaxRobots; ++w) {
      if (!comm[w]) continue;
      const RobotId id = *RobotId::from_wire(w);
      const TeamConfig& team = id.team == TeamColour::kRed ? setup.home : setup.away;
      if (!teamcomm::is_send_tick(tick, id.player, team.teamcomm.send_every_ticks)) continue;
      for (int m = 0; m < kMaxRobots; ++m) {
        if (m == w || !comm[m] || m / kPlayersPerTeam != w / kPlayersPerTeam) continue;
        if (!mailboxes[m]->accept(reports[w])) ++(m < kPlayersPerTeam ? out.home : out.away).refused_reports;
      }
    }
    world.step(commands);
    if (ref.clock_running()) {
      ++clock_ticks;
      if (auto side = possessing_side(world)) ++possession[*side];
    }
    ++out.ticks;
    if (progress && out.ticks % kProgressTicks == 0) progress(out.ticks);
  }
  const GameState& final_state = ref.state();
  out.home.goals = final_state.team(TeamColour::kRed).score;
  out.away.goals = final_state.team(TeamColour::kBlue).score;
  if (clock_ticks > 0) {
    out.home.possession = static_cast<double>(possession[0]) / clock_ticks;
    out.away.possession = static_cast<double>(possession[1]) / clock_ticks;
  }
  for (int w = 0; w < kMaxRobots; ++w) (w < kPlayersPerTeam ? out.home : out.away).kicks += world.robot(w).kicks;
  return out;
}

}  // namespace legged::launch::eval
