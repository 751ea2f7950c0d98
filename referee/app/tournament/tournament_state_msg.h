// The TournamentState sample (idl/tournament.idl) of a tournament and its
// matches' live progress. Pure: no DDS, no clock; the caller numbers the
// revisions and publishes.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "referee/tournament/tournament.h"
#include "tournament.h"

namespace legged::referee {

enum class MatchStatus { kWaiting, kScheduled, kPlaying, kFinished, kForfeit };
msg::TournamentMatchStatus to_wire(MatchStatus s);
const char* match_status_name(MatchStatus s);

// What the tournament referee knows of one match beyond its result.
struct MatchLive {
  MatchStatus status = MatchStatus::kWaiting;
  int domain = -1;          // while scheduled or playing, and kept once finished
  int attempt = 0;          // plays started in this run
  int home_goals = 0;       // the live score while playing
  int away_goals = 0;
  int half = 0;             // 0 before its first tick
  double half_remaining_s = 0.0;
  int64_t tick = -1;        // newest tick decided
  std::string log_path;     // empty: no log
};

struct TournamentStateInfo {
  std::string out_dir;
  int jobs = 1;
  bool failed = false;
  std::string failure;
};

// The whole state: pools with their tables, every match in schedule order
// (teams as far as known; a recorded result overrides the live score;
// forfeits say so), the placings once known. `live` may lack matches (they
// are waiting). `result_path` of match id is `result_path_of(id)`, set for
// finished and forfeited matches. Strings longer than the wire's bounds
// are cut to fit. Revision 0: the caller sets it.
msg::TournamentState to_state_msg(const tournament::Tournament& t, const std::map<std::string, MatchLive>& live,
                                  const TournamentStateInfo& info,
                                  const std::map<std::string, std::string>& result_paths);

}  // namespace legged::referee
