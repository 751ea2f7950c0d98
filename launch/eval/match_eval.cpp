#include "launch/eval/match_eval.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/core/rng.h"
#include "engine/in_process_match.h"
#include "robot/core/robot_brain.h"
#include "worldsim/physics/world.h"

namespace legged::launch::eval {
namespace {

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

Expected<MatchOutcome> play_match(const MatchEvalSetup& setup, const MatchProgress& progress,
                                  const MatchEvents& events) {
  engine::MatchDef def;
  def.field = setup.field;
  def.robot = setup.robot;
  def.robot_distance = setup.robot_distance;
  def.rules = setup.rules;
  def.teams = {setup.home, setup.away};
  def.teamcomm = {setup.teamcomm_home, setup.teamcomm_away};
  def.seed = setup.seed;
  def.camera = worldsim::CameraMode::kBlobs;

  MatchOutcome out;
  std::array<int64_t, 2> possession{};
  int64_t clock_ticks = 0;
  std::array<int, kMaxRobots> kicks{};
  engine::InProcessMatch match(std::move(def));
  const auto summary = match.run([&](const engine::TickView& v) {
    for (const referee::GameEvent& e : v.step->events) {
      if (events) events(e);
      if (!e.team) continue;
      SideOutcome& side = *e.team == TeamColour::kRed ? out.home : out.away;
      if (e.type == RefereeEventType::kPenalized) ++side.penalties;
      if (e.type == RefereeEventType::kGoal) ++side.goals_by_half[v.step->state.half == 1 ? 0 : 1];
    }
    for (int w = 0; w < kMaxRobots; ++w) {
      const robot::RobotOutputs& o = *v.outputs[w];
      SideOutcome& side = w < kPlayersPerTeam ? out.home : out.away;
      ++side.skills[o.skill];
      if (ball_in_view(o.trace.blobs)) {
        ++side.ball_in_view_ticks;
        if (!o.trace.percepts.ball.seen) ++side.ball_unseen_ticks;
      }
      kicks[w] = v.world->robot(w).kicks;
    }
    if (v.referee->clock_running()) {
      ++clock_ticks;
      if (auto side = possessing_side(*v.world)) ++possession[*side];
    }
    ++out.ticks;
    if (progress && out.ticks % kProgressTicks == 0) progress(out.ticks);
  });
  if (!summary) return Status::Error("match-eval: seed " + std::to_string(setup.seed) + ": " + summary.status().message());
  out.home.goals = summary->score[0];
  out.away.goals = summary->score[1];
  for (int w = 0; w < kMaxRobots; ++w) {
    (w < kPlayersPerTeam ? out.home : out.away).refused_reports += static_cast<int>(summary->refused_reports[w]);
  }
  if (clock_ticks > 0) {
    out.home.possession = static_cast<double>(possession[0]) / clock_ticks;
    out.away.possession = static_cast<double>(possession[1]) / clock_ticks;
  }
  for (int w = 0; w < kMaxRobots; ++w) (w < kPlayersPerTeam ? out.home : out.away).kicks += kicks[w];
  return out;
}

}  // namespace legged::launch::eval
