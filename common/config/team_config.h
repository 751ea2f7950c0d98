// A team's configuration (configs/teams/<name>.yaml). Teams differ only by
// these files, never by code forks. Each section belongs to one stage of the
// robot; later capabilities add sections, all optional with defaults.
#pragma once

#include <optional>
#include <string>

#include "common/config/walk_profile.h"
#include "common/core/walk_type.h"
#include "common/core/status.h"
#include "common/core/timing.h"

namespace legged {

// Which motion stage turns the behaviour's walk into joint frames
// (robot/core/robot_brain.h): PWalk (robot/motion/pwalk_motion.h, the
// default, for worlds that move bodies by their legs) or the thin stage
// (standing legs, for `worldsim --legs off`).
enum class WalkMotion { kPWalk, kThin };

// "pwalk", "thin"; parse returns false for anything else.
const char* walk_motion_name(WalkMotion m);
bool parse_walk_motion(const std::string& text, WalkMotion* out);

// How the team walks, as PWalk parameters would give it (seed appendix:
// "a step" is one half locus cycle of PG x 8 ms).
struct TeamWalkDef {
  WalkMotion motion = WalkMotion::kPWalk;  // key walk.motion
  WalkType walk_type = WalkType::kTrot;  // a gait: key walk.walk_type, 0 fast trot or 1 trot
  int pg = 80;                          // points on the ground per step
  double max_forward_m_per_step = 0.09; // about 850 cm/min at PG 80
  double max_left_m_per_step = 0.04;
  double max_turn_rad_per_step = 0.6981;  // 40 degrees
  // Key walk.profile: a walk profile's name (configs/walks/<name>.yaml) or
  // a file (a value with '/' or ending .yaml; relative to the team file's
  // directory). Its walk_type and pg replace the keys above, its
  // max_forward_m_per_step (if any) the team's unless the team sets it,
  // and PWalk takes its stance and odometry calibration for that walk
  // type instead of the appendix table's and robot.yaml's.
  std::optional<WalkProfile> profile;
  double step_period_s() const { return pg * kEffectorFrameS; }
};

// The simple behaviour, the baseline the seed's roles are measured against:
// find the ball, walk at it, push it toward the target goal.
struct SimpleBehaviourDef {
  double behind_ball_m = 0.18;          // approach point behind the ball
  double aligned_rad = 0.45;            // ball and target goal this close in bearing: push
  double search_turn_fraction = 0.6;    // of max turn, while looking for the ball
  double reaction_ticks = 0;            // ticks the team reacts late by (McGill)
  double ball_memory_s = 1.5;           // keep walking at a ball unseen this long
};

// Which behaviour plays (robot/behaviour/behaviour.h): the seed's roles
// (chapter 8: player 1 Goalie, players 2-3 Forwards, docs/behaviour.md) or
// the simple chase-and-push baseline (robot/behaviour/simple_behaviour.h).
enum class BehaviourKind { kSimple, kSeed };

// "simple", "seed"; parse returns false for anything else.
const char* behaviour_kind_name(BehaviourKind k);
bool parse_behaviour_kind(const std::string& text, BehaviourKind* out);

// The seed's skill and strategy parameters (chapters 7 and 8; keys
// behaviour.*). Distances in metres, angles in degrees as the seed gives
// them (converted where used), durations in ticks of 40 ms.
struct BehaviourDef {
  BehaviourKind kind = BehaviourKind::kSimple;  // absent section: the simple baseline
  // Skills (seed 7).
  double approach_speed_fraction = 0.8;   // KickBall/DribbleBall approach, of max forward
  double kick_heading_deg = 15.0;         // ball heading allowed while approaching a kick
  int kick_align_steps = 2;               // rotational steps to align before the kick
  double kick_range_m = 0.45;             // start a kick approach from this close
  double kick_aim_deg = 25.0;             // target goal this close to the ball's bearing: kick
  bool kick_enabled = true;               // false: the team never kicks (LRP)
  double behind_ball_m = 0.20;            // GetBehindBall target point behind the ball
  double circle_radius_m = 0.25;          // GetBehindBall circling point's distance from the ball
  double dribble_heading_deg = 15.0;      // ball heading allowed for a dribble
  double dribble_range_m = 0.35;          // ball this close: dribble rather than bunt
  int dribble_blind_ticks = 20;           // walk on blind after losing sight
  int dribble_knock_ticks = 5;            // each mouth knock extends the blind walk
  double bunt_side_gain = 0.5;            // sideways walk per radian of target heading, of max left
  // Forward (seed 8.1).
  double teammate_backoff_m = 0.15;       // gap to a teammate that makes it back up
  double backoff_ignore_ball_m = 0.20;    // ... unless the ball is this close
  double find_turn_deg = 45.0;            // findBall's body turns
  int find_turns = 6;                     // turns before going to the defensive position
  double charge_line_up_deg = 30.0;       // in region 6: line up this well before charging
  // With teammates' reports: keep out of the own penalty region (grown by
  // the margin) while a teammate holds it (roles/penalty_fence.h).
  bool penalty_fence = true;
  double penalty_fence_margin_m = 0.15;
  // Goalie (seed 8.2).
  double goalie_defend_radius_m = 0.45;   // on the ball-goal line this far from the goal
  double goalie_clear_start_m = 0.80;     // ball this close to the own goal: clear
  double goalie_clear_end_m = 1.20;       // ... until the ball is this far
  // Team (calling the ball from teammates' reports).
  bool call_ball = true;                  // use teammates' reports to decide who takes the ball
  double call_hysteresis_s = 0.6;         // a taker keeps the ball unless beaten by this much
};

// How the robot localises (robot/localisation/localised_world_model.h).
// Absent section: dead reckoning from the kick-off placement. Unknown
// methods are a load error naming the key.
enum class LocalisationMethod { kDeadReckoning, kSeed, kMcl };

// "dead_reckoning", "seed", "mcl"; parse returns false for anything else.
const char* localisation_method_name(LocalisationMethod m);
bool parse_localisation_method(const std::string& text, LocalisationMethod* out);

struct LocalisationDef {
  LocalisationMethod method = LocalisationMethod::kDeadReckoning;
  int mcl_particles = 300;              // MCL only
  // Key seed_improvements: the improvements beyond the report in the seed
  // method (robot/localisation/seed/seed_localiser.h rules 3'-6':
  // triangulation conditioning, outlier gating, field clamp) and in the
  // ball model both localisers use (ball_model.h: a far sighting replaces
  // the stored ball); false runs the report's rules exactly.
  bool seed_improvements = true;
};

// Team messages (teamcomm/, docs/teamcomm.md): how often a robot tells its
// teammates, and how old a teammate's report may be and still be used.
struct TeamcommDef {
  int send_every_ticks = 5;     // a report every 5 ticks = 5 Hz at 25 Hz
  int stale_after_ticks = 25;   // reports older than 1 s are not delivered
};

struct TeamConfig {
  std::string name;           // file stem, e.g. "unsw"
  std::string display_name;   // e.g. "UNSW United"
  TeamWalkDef walk;
  SimpleBehaviourDef simple;
  BehaviourDef behaviour;
  LocalisationDef localisation;
  TeamcommDef teamcomm;

  static Expected<TeamConfig> load(const std::string& path);
};

}  // namespace legged
