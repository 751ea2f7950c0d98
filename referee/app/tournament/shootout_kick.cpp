#include "referee/app/tournament/shootout_kick.h"

#include <cstdio>
#include <utility>

#include "common/core/game_state.h"
#include "common/core/rng.h"
#include "common/core/robot_id.h"
#include "common/field/kickoff.h"
#include "engine/session.h"
#include "worldsim/physics/world.h"

namespace legged::referee {

namespace {

// Placement jitter of the striker (a hand placement is never exact).
constexpr double kJitterLateralM = 0.02;
constexpr double kJitterHeadingRad = 0.03;
// The goalie's guess: anywhere in this fraction of the half mouth.
constexpr double kGoalieGuessFraction = 0.8;
// The ball has left the spot: the striker touched it, the goalie may move.
constexpr double kBallTouchedM = 0.02;

// The game as one robot is told it: SET for the first set_ticks ticks, then
// PLAYING; a held goalie is told SET throughout, so it keeps its line.
GameState game_at(int64_t tick, const KickSetup& setup, bool held) {
  GameState g;
  g.tick = tick;
  g.state = tick < setup.set_ticks || held ? PlayState::kSet : PlayState::kPlaying;
  g.kickoff_team = TeamColour::kRed;
  g.team(TeamColour::kRed).attacks_yellow = true;
  g.team(TeamColour::kBlue).attacks_yellow = false;
  g.team(TeamColour::kRed).name = setup.striker.name;
  g.team(TeamColour::kBlue).name = setup.goalie ? setup.goalie->name : "";
  return g;
}

}  // namespace

FieldModel penalty_arena(const FieldModel& field, double run_up_m) {
  FieldDef arena = field.def();
  arena.length_m = 2.0 * (arena.penalty_depth_m + run_up_m - kKickoffStrikerBehindBallM);
  return FieldModel(arena);
}

Vec2 penalty_spot(const FieldModel& arena) { return {arena.half_length_m() - arena.def().penalty_depth_m, 0.0}; }

uint64_t kick_seed(uint64_t match_seed, int side, int number) {
  // Stream ids above every RngEntity, one per side and kick.
  RngStream rng(match_seed, 1000 + static_cast<uint64_t>(side) * 1000 + static_cast<uint64_t>(number));
  return rng.next_u64();
}

KickOutcome simulate_kick(const KickSetup& setup) {
  const FieldModel arena = penalty_arena(setup.field, setup.run_up_m);
  RngStream placement(setup.seed, RngEntity::kTournament);
  const RobotId striker{TeamColour::kRed, 2};
  const RobotId goalie{TeamColour::kBlue, 1};
  // The striker stands run_up_m straight behind the ball facing the goal,
  // a hand placement off by a little.
  const Vec2 spot = penalty_spot(arena);
  const Pose2D striker_pose{spot.x - setup.run_up_m, placement.uniform(-kJitterLateralM, kJitterLateralM),
                            placement.uniform(-kJitterHeadingRad, kJitterHeadingRad)};
  // The goalie guesses: it takes its place on the line at a seeded point of
  // the mouth, as a keeper picks a side.
  const double half_mouth = arena.def().goal_width_m / 2.0;
  Pose2D goalie_pose = kickoff_pose(arena, goalie, /*attacks_yellow=*/false, /*kicking_off=*/false);
  goalie_pose.x_m = arena.half_length_m() - kGoalieFromLineM;
  goalie_pose.y_m = placement.uniform(-kGoalieGuessFraction, kGoalieGuessFraction) * half_mouth;

  engine::SessionDef def;
  def.world.field = arena;
  def.world.robot = setup.robot;
  def.robot_distance = setup.robot_distance;
  def.world.seed = setup.seed;
  def.robots.push_back({striker, setup.striker, striker_pose, nullptr, false});
  if (setup.goalie) def.robots.push_back({goalie, *setup.goalie, goalie_pose, nullptr, false});
  def.ball_m = spot;
  engine::Session session(std::move(def));

  const int64_t total = setup.set_ticks + static_cast<int64_t>(setup.duration_s / kTickS + 0.5);
  KickOutcome outcome;
  // The goalie keeps its line until the striker has touched the ball (as
  // in football), then plays its role.
  bool ball_touched = false;
  for (int64_t tick = 0; tick < total; ++tick) {
    const worldsim::World& world = session.world();
    ball_touched = ball_touched || (world.ball().position_m - spot).norm() > kBallTouchedM;
    const Status st = session.step([&](RobotId id, int64_t t) {
      const bool held = id == goalie && (!setup.goalie_plays || !ball_touched);
      return game_at(t, setup, held);
    });
    outcome.ticks = tick + 1;
    if (!st.ok()) {
      std::fprintf(stderr, "error: penalty kick: %s\n", st.message().c_str());
      break;
    }
    if (auto g = world.ball_in_goal()) {
      outcome.goal = *g == GoalColour::kYellow;
      break;
    }
  }
  outcome.ball_end_m = session.world().ball().position_m;
  return outcome;
}

Expected<referee::tournament::Shootout> simulate_shootout(const ShootoutSetup& setup) {
  using referee::tournament::Kick;
  using referee::tournament::Side;
  auto kick = [&setup](const Kick& k) {
    const bool home = k.side == Side::kHome;
    KickSetup ks{setup.field,
                 setup.robot,
                 setup.robot_distance,
                 home ? setup.home : setup.away,
                 home ? setup.away : setup.home,
                 kick_seed(setup.match_seed, home ? 0 : 1, k.number),
                 setup.kick_duration_s};
    return simulate_kick(ks).goal;
  };
  // Still level after the cap: a lot from the match seed (a stream of its
  // own, above every kick's).
  auto lot = [&setup] {
    RngStream rng(setup.match_seed, 999);
    return rng.uniform(0.0, 1.0) < 0.5 ? Side::kHome : Side::kAway;
  };
  return referee::tournament::run_shootout(kick, setup.max_sudden_death_rounds, lot);
}

}  // namespace legged::referee
