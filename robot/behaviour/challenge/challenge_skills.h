// The striker challenge's skills (seed 9.2.2), each one tick at a time.
//
// REQUIRES: SkillInputs for the tick (the WorldState, the sensors, the aim
//           and the defensive position relative to the body, the
//           SkillContext with the team's walk and head limits, the
//           ChallengeParams, the field), and the skill's SkillMemory, reset
//           (SkillMemory{}) whenever the skill starts.
// PROVIDES: step_skill(): the tick's WalkCommand (legs and head) and whether
//           the skill is still running, done (finished or timed out: the
//           next skill of its run may start) or failed (its precondition
//           broke: the run is dropped and the tree decides again).
// What each does, and how our body (PWalk: walk type, forward/left/turn,
// head, mouth; no free leg control) stands in for the seed's:
//   POSDEFENSE   forward/left along the vector to the defensive position,
//                scaled out to the walk's ellipse of per-step maxima; body
//                turned to the ball if seen in the last 3 s, else to the
//                target goal; head panning +-40 degrees. Within kArrivedM:
//                done, watching that ball, or turning on the spot looking
//                round when there is none.
//   FINDBU       backward at full speed, head sweeping side to side low;
//                done after 5 steps, or (a robot confined to the front
//                half) at its halfway line. Failed (= found) once the ball
//                is seen.
//   FINDTURN     turn on the spot toward the side the world model puts the
//                ball (else the target goal), head scanning (ScanForBall);
//                done after 360 degrees. Failed (= found) once seen.
//   GAINCONFIDENCE  stand still (triangulation needs a stationary robot),
//                head level sweeping the beacons; when pose confidence
//                reaches params.confident (or after kGainTimeoutS) the gaze
//                goes back to the remembered ball for kLookBackTicks: done.
//   REACHOUT     the low stance (walk type kLowStanceWalkType, the seed's
//                crouch) entered over kReachOutTicks (the seed's 10 small
//                increments), standing, head tracking the ball: done.
//   TOUCHCHEST   creep at the ball in the low stance at kCreepFraction,
//                head held high (kChinClearTiltRad) so the ball passes
//                under the chin; 4 steps after the ball leaves the view the
//                head comes down on it: done. Failed if seen again farther
//                than kLostTouchM or off to the side, or after kTouchTimeoutS.
//   CHINWALK     walk to the aim with the mouth slightly open resting on the
//                ball (head down), turning gently (at most kChinTurnRad per
//                step); the ball is sensed by the chin switch or mouth load.
//                Unsensed for one step: failed. Pose confidence below
//                params.low_confidence and no goal in view: stop and look up
//                for beacons (at most kGainTimeoutS). Done when ready to
//                shoot (ChallengeParams::shoot_*).
//   SHOOT        the kick (walk type kKickWalkType) for kKickTicks: done.
//   ALIGN        circle sideways round the ball facing it, keeping
//                kAlignDistanceM, the sideways step proportional to the
//                line-up error up to the full step (kAlignFullSideRad);
//                while it is full the way round chosen first is kept (near
//                180 degrees the error's sign flips with belief noise);
//                done when aligned (never times out itself; the tree
//                re-decides every tick).
//   GOSIDE       walk to the point kSideM beside the ball and a little behind
//                it, on the robot's side unless the ball is within kSideM
//                of a side wall (then the centre side), facing the ball.
//   GOBEHIND     GetBehindBall (seed 7.1) toward the aim, head tracking.
#pragma once

#include "common/field/field_model.h"
#include "robot/behaviour/challenge/challenge_params.h"
#include "robot/behaviour/challenge/challenge_skill.h"
#include "robot/behaviour/challenge/line_up.h"
#include "robot/behaviour/skills/scan_for_ball.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::challenge {

constexpr double kArrivedM = 0.20;  // pose beliefs jitter by about this much
constexpr int kFindBackSteps = 5;
constexpr double kPanSweepRad = 0.698;  // 40 degrees
constexpr int kPanSweepTicks = 40;      // one side to the other
constexpr double kGainTimeoutS = 4.0;
constexpr int kLookBackTicks = 8;
constexpr int kReachOutTicks = 10;
constexpr double kCreepFraction = 0.45;
constexpr double kChinClearTiltRad = -0.10;
constexpr int kTouchSteps = 4;
constexpr double kLostTouchM = 0.45;
constexpr double kTouchTimeoutS = 8.0;
constexpr double kChinWalkFraction = 0.6;
constexpr double kChinTurnRad = 0.25;
constexpr double kChinMouthRad = -0.2;
constexpr double kBallFeltLoad = 0.15;
constexpr double kAlignDistanceM = 0.22;
static_assert(kLineUpStandM == kAlignDistanceM, "line_up.h's standing point is where ALIGN holds the body");
constexpr double kSideM = 0.35;

struct SkillInputs {
  const WorldState* world = nullptr;
  skills::SkillSensors sensors;
  Vec2 aim_m;      // body frame: where the ball goes (CHINWALK walks and SHOOT kicks toward it)
  Vec2 line_up_m;  // body frame: the point ALIGN and GOBEHIND line the ball up with (line_up_point)
  Vec2 defence_m;  // body frame
  const skills::SkillContext* ctx = nullptr;
  const ChallengeParams* params = nullptr;
  const FieldModel* field = nullptr;
};

enum class SkillResult { kRunning, kDone, kFailed };

struct SkillStep {
  WalkCommand walk;
  SkillResult result = SkillResult::kRunning;
};

// Per-skill state; reset when a skill starts.
struct SkillMemory {
  int ticks = 0;            // ticks this skill has run (before this one)
  double turned_rad = 0.0;  // FINDTURN
  int turn_dir = 0;         // FINDTURN: +1 ccw, -1 cw; 0 not chosen yet
  int align_dir = 0;        // ALIGN: the way round while the sideways step is saturated (+1: error > 0)
  int unseen_ticks = 0;     // TOUCHCHEST
  int unfelt_ticks = 0;     // CHINWALK
  int look_ticks = 0;       // GAINCONFIDENCE / CHINWALK's look for beacons
  int back_ticks = 0;       // GAINCONFIDENCE looking back at the ball
  bool scanning = false;
  skills::ScanForBall scan;
};

SkillStep step_skill(ChallengeSkill skill, const SkillInputs& in, SkillMemory* memory);

// The line-up error (radians): how far the robot-ball direction is from the
// ball-aim direction, counter-clockwise positive. Ball and aim body frame.
double line_up_error_rad(const Vec2& ball_m, const Vec2& aim_m);
bool is_aligned(const Vec2& ball_m, const Vec2& aim_m, const ChallengeParams& params);

// The point to line the ball up with (line_up_point, reachable_line_up_point)
// is line_up.h's.

// Walk along `to_m` (body frame) at the largest step in the ellipse of the
// per-step maxima, slowing within a step of it; turn by face_rad.
WalkCommand walk_along(const Vec2& to_m, double face_rad, const skills::SkillContext& ctx);

}  // namespace legged::robot::challenge
