// The challenge harness behind `legged challenge` (seed 9.1): one trial of
// a RoboCup 2000 challenge played in ONE process with the real cores, as
// match_eval.h does for matches: a worldsim::World with bodies moved by
// their legs, a robot::RobotBrain per challenge robot running the
// challenge behaviour (robot/behaviour/challenge/), the blob camera. No
// referee core: the harness is the referee (the game is PLAYING from tick
// 0; it watches the ball and the clock).
//
// REQUIRES: ChallengeSetup: field, robot model, the team config the robots
//           run (walk, head, behaviour parameters, localisation), the
//           challenge, the trial's seed, the time limit (0: the rules' 3
//           minutes for the striker, 4 for the others).
// PROVIDES: ChallengeOutcome, scored as the rules say: a goal in the target
//           (yellow) goal within the limit scores, with its time; else the
//           ball's distance to the target goal-mouth centre when the time
//           ran out (or when it went into the own goal, which ends the
//           trial unscored). Also: the kicks, the robot-ticks per skill, the
//           ticks a collaboration robot's body was outside its half (from
//           world truth; the rules forbid it), whether the collaboration's
//           pass happened (the ball crossed from the passer's half into the
//           shooter's, the shooter touched it there, and no other robot
//           touched it between that touch and the goal), and for the obstacles
//           challenge the contacts (from world truth: each time a
//           challenge robot's body comes within kContactGapM of an
//           obstacle's body, counted once per approach).
// The robots are NOT told where they start: their world models begin at
// the kick-off placement, as after any reset, and must localise (the tree's
// GAINCONFIDENCE) as the seed's did.
// Deterministic: the same setup (seed included) gives the same outcome.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/field/field_model.h"
#include "launch/eval/challenge_setup.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::launch::eval {

// Touching bodies' rectangles stay 2 cm apart in the world (Box2D's 1 cm
// polygon skin on each, as worldsim/sensors/robot_sensors.h notes), so a
// contact is a gap up to that plus half a centimetre.
constexpr double kContactGapM = 0.025;

struct ChallengeSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  TeamConfig team;
  ChallengeKind kind = ChallengeKind::kStriker;
  uint64_t seed = 1;
  double time_limit_s = 0.0;    // 0: the rules' limit for the kind
  bool avoid_obstacles = true;  // obstacles challenge: planner and IR step-away (false: the plain striker)
};

// Whether two robot bodies (rectangles of `body` at the poses) are within
// kContactGapM of touching, measured along the line between their centres
// (each body's extent to its edge in that direction): exact for bodies
// side by side or nose to tail, an underestimate of contact corner to
// corner (a corner that reaches past that line is not seen).
bool bodies_in_contact(const Pose2D& a, const Pose2D& b, const BodyDef& body);
// The gap between the two bodies along that line (negative: overlapping).
double body_gap_m(const Pose2D& a, const Pose2D& b, const BodyDef& body);
// The gap between a body (rectangle of `body` at `pose`) and the ball (a
// circle of ball_radius_m at ball_m): exact; negative when they overlap.
double ball_gap_m(const Pose2D& pose, const Vec2& ball_m, double ball_radius_m, const BodyDef& body);

// The collaboration challenge's pass, watched tick by tick from world
// truth: the passer plays in the half x <= 0, the shooter in x >= 0. The
// pass has happened once the shooter touches (ball_gap_m <= kContactGapM)
// a ball that crossed the halfway line from the passer's half and has not
// been back since; a touch by the passer afterwards undoes it (the pass
// must come before the shot).
class PassWatch {
 public:
  PassWatch(double ball_radius_m, const BodyDef& body, const Vec2& ball_start_m)
      : ball_radius_m_(ball_radius_m), body_(body), ball_x_before_m_(ball_start_m.x) {}
  void observe(const Vec2& ball_m, const Pose2D& passer, const Pose2D& shooter);
  bool passed() const { return passed_; }

 private:
  double ball_radius_m_;
  BodyDef body_;
  double ball_x_before_m_;
  bool crossed_ = false;
  bool passed_ = false;
};

// The rules' limit: 180 s for the striker, 240 s for the others.
double rules_time_limit_s(ChallengeKind kind);

struct ChallengeOutcome {
  ChallengeLayout layout;
  bool scored = false;
  bool own_goal = false;
  double time_s = 0.0;          // scored: when; else the time played
  double ball_to_goal_m = 0.0;  // at the end (0 when scored)
  int64_t ticks = 0;
  int kicks = 0;
  int contacts = 0;                       // obstacles challenge
  double closest_gap_m = 1e9;             // obstacles challenge: the least body_gap_m to an obstacle
  int64_t outside_half_ticks = 0;         // collaboration
  bool passed = false;                    // collaboration: the pass the rules require, before the goal
  std::map<std::string, int64_t> skills;  // robot-ticks per RobotOutputs::skill
  // Obstacles challenge: the contacts by the skill the robot ran in the tick each began.
  std::map<std::string, int> contact_skills;
};

using ChallengeProgress = std::function<void(int64_t ticks)>;

// One challenge robot's tick for --trace: world truth beside the belief.
struct ChallengeTraceRow {
  int64_t tick = 0;
  int wire_id = 0;
  Pose2D truth;
  Vec2 ball_truth_m;
  robot::Belief belief;
  std::string skill;
};
using ChallengeTrace = std::function<void(const ChallengeTraceRow&)>;
constexpr int64_t kChallengeProgressTicks = 1500;

ChallengeOutcome run_challenge(const ChallengeSetup& setup, const ChallengeProgress& progress = {},
                               const ChallengeTrace& trace = {});

// The seed of trial `index` (0-based) of a series started from `base`.
uint64_t trial_seed(uint64_t base, int index);

}  // namespace legged::launch::eval
