// Which behaviour plays and the seed's skill and strategy parameters
// (section `behaviour` of a team config; chapters 7 and 8 of the report,
// docs/behaviour.md). make_behaviour (behaviour.h) picks the behaviour by
// `kind`; SeedBehaviour (seed_behaviour.h), its roles and skills read the
// rest. Distances in metres, angles in degrees as the seed gives them
// (converted where used), durations in ticks of 40 ms.
#pragma once

#include <string>

#include "common/config/config_reader.h"

namespace legged {

// The seed's roles (chapter 8: player 1 Goalie, players 2-3 Forwards) or
// the simple chase-and-push baseline (simple_behaviour.h).
enum class BehaviourKind { kSimple, kSeed };

// "simple", "seed"; parse returns false for anything else.
const char* behaviour_kind_name(BehaviourKind k);
bool parse_behaviour_kind(const std::string& text, BehaviourKind* out);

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
  // Team (calling the ball from teammates' reports, team/ball_call.h).
  bool call_ball = true;                  // use teammates' reports to decide who takes the ball
  double call_hysteresis_s = 0.6;         // a taker keeps the ball unless beaten by this much
};

// Reads the keys above of `section` into *def (absent keys keep their
// values). Errors are recorded in `section` and returned by its root's
// finish(): an unknown kind, a value out of range, goalie_clear_end_m
// below goalie_clear_start_m, and, with kind simple, any other key (the
// simple behaviour reads none of them).
void read_config(ConfigMap section, BehaviourDef* def);

}  // namespace legged
