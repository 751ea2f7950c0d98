// The definition of a tournament (configs/tournaments/<name>.yaml): the
// twelve teams by team-config name, which of them the draw must keep apart,
// the points for a result, the match length and the forfeits known in
// advance.
//
// Contract:
//   load_tournament(path)     -> TournamentDef or "file:line: key: what"
//   validate_tournament(def)  -> Ok or "tournament: what" (for defs built in code)
// The format is fixed by the seed (chapter 10): 12 teams, 4 pools of 3, the
// first two of each pool to the quarter-finals. A default TournamentDef is
// not valid (it has no teams).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged::referee::tournament {

inline constexpr int kPoolCount = 4;
inline constexpr int kPoolSize = 3;
inline constexpr int kTeamCount = kPoolCount * kPoolSize;

struct PointsDef {
  int win = 3;
  int draw = 1;
  int loss = 0;
};

// `team` forfeits its round-robin matches against `against`; an empty
// `against` means every round-robin match of the team. A forfeit that names
// an opponent outside the team's pool (the draw decides) has no effect.
// Knockout matches are always played.
struct ForfeitDef {
  std::string team;
  std::vector<std::string> against;
};

struct TournamentDef {
  std::string name;          // file stem, e.g. "robocup2000"
  std::string display_name;  // for reports, e.g. "RoboCup 2000"
  uint64_t seed = 2000;      // the draw, the lots and the match seeds
  double half_s = 600.0;     // seed 1.2: two 10-minute halves
  PointsDef points;
  std::vector<std::string> teams;  // kTeamCount distinct team-config names
  // Each group's members go to different pools (at most kPoolCount each).
  std::vector<std::vector<std::string>> separate;
  std::vector<ForfeitDef> forfeits;
  int forfeit_goals = 3;             // a forfeit is recorded as forfeit_goals-0
  int max_sudden_death_rounds = 50;  // a shoot-out longer than this is an error

  // True when `team` forfeits its round-robin match against `opponent`.
  bool forfeits_against(const std::string& team, const std::string& opponent) const;
};

Expected<TournamentDef> load_tournament(const std::string& path);

// The checks load_tournament makes, for a def built in code.
Status validate_tournament(const TournamentDef& def);

}  // namespace legged::referee::tournament
