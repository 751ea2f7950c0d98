// One penalty-shoot-out kick, simulated in process with the pure cores
// (DESIGN section 3 allows hosting them together for evaluation): a
// worldsim::World with two bodies, each driven by a full robot::RobotBrain
// with its own team config, the same cores the match processes run.
//
// REQUIRES: a KickSetup (field, robot model, the kicking team's config, the
//           defending team's config or none, the kick's seed, its length).
// PROVIDES: KickOutcome: goal or not, the ticks simulated, where the ball
//           ended.
// The kick (all placements are the harness's, as the referee's hands):
//   - the arena is the match field cut short (penalty_arena): both goal
//     ends as in the match, its length chosen so that the striker's
//     kick-off placement (kickoff_pose, which every world model assumes in
//     SET, and robot/ cannot be told otherwise) is exactly where it stands
//     for the kick. So beliefs start right, as after a kick-off;
//   - the ball rests on the penalty spot: on the long axis, penalty_depth_m
//     (0.65 m) in front of the yellow goal line (the seed names no spot);
//   - the striker is red player 2 (red attacks yellow), run_up_m straight
//     behind the ball facing the goal, with a seeded jitter of +-2 cm
//     sideways and +-0.03 rad;
//   - the goalie, when there is one, is blue player 1 (blue defends yellow)
//     kGoalieFromLineM in front of its goal line facing the striker, at a
//     seeded point across the mouth (its guess, within 0.8 of the half
//     mouth). It keeps its line until the striker has touched the ball
//     (the ball 2 cm off the spot, as in football), then plays its Goalie
//     role (seed 8.2) with the game in PLAYING. KickSetup::goalie_plays =
//     false holds it in SET throughout: it stands, tracking nothing, and
//     saves what its body covers (the behaviour before the Goalie role);
//   - every other body is off the field;
//   - set_ticks SET ticks, then PLAYING for duration_s; a goal is
//     World::ball_in_goal() == yellow at any tick; the kick ends there, at
//     the time limit, or when the ball is in the other goal.
// How often each team scores (against a goalie that plays, one held, an
// empty goal): `legged shootout-eval` (launch/eval/shootout_eval.h); the
// table and its command are in docs/referee.md.
// Pure and deterministic: the same setup (seed included) gives the same
// outcome. The world's walk slip and the placements come from the seed.
#pragma once

#include <cstdint>
#include <optional>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/geometry.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "referee/tournament/shootout.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::referee {

// Ball centre to striker body centre: half the 0.24 m body, the ball's
// radius and a short run-up (from closer the ball starts below the
// camera's view and the striker searches first).
constexpr double kStrikerRunUpM = 0.35;
// PLAYING time of one kick: the slowest walks (about 0.08 m/s) need about
// 12 s to dribble the ball 0.65 m into the goal from the run-up.
constexpr double kKickDurationS = 15.0;
// The goalie's body centre in front of its goal line: half the body and a
// little, so it stands on the line without being inside the goal.
constexpr double kGoalieFromLineM = 0.14;

struct KickSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  TeamConfig striker;
  std::optional<TeamConfig> goalie;  // none: an empty goal
  uint64_t seed = 1;
  double duration_s = kKickDurationS;  // PLAYING time
  int set_ticks = 5;
  double run_up_m = kStrikerRunUpM;  // ball centre to striker body centre
  bool goalie_plays = true;  // false: the goalie is held in SET on its line
};

struct KickOutcome {
  bool goal = false;
  int64_t ticks = 0;
  Vec2 ball_end_m;
};

// The kick-off striker's distance behind the centre spot (common/field/kickoff.cpp).
constexpr double kKickoffStrikerBehindBallM = 0.17;

// The field a kick is played on: `field` cut short so that the kick-off
// placement of a striker (kKickoffStrikerBehindBallM behind the centre)
// stands run_up_m behind the penalty spot; the goal ends are `field`'s.
FieldModel penalty_arena(const FieldModel& field, double run_up_m);
// penalty_depth_m in front of the yellow (+x) goal line, on the long axis.
Vec2 penalty_spot(const FieldModel& arena);

KickOutcome simulate_kick(const KickSetup& setup);

// The seed of one kick of a shoot-out: from the match seed, the kicking
// side (0 home, 1 away) and its kick number (1-based), so every kick of
// every shoot-out differs and re-running a shoot-out repeats it.
uint64_t kick_seed(uint64_t match_seed, int side, int number);

// A whole shoot-out (referee/tournament/shootout.h's rules) of simulated
// kicks: each home kick is `home`'s striker against `away`'s goalie and the
// other way round, seeded by kick_seed(match_seed, side, number).
struct ShootoutSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  TeamConfig home;
  TeamConfig away;
  uint64_t match_seed = 1;
  double kick_duration_s = kKickDurationS;
  int max_sudden_death_rounds = 50;
};
Expected<referee::tournament::Shootout> simulate_shootout(const ShootoutSetup& setup);

}  // namespace legged::referee
