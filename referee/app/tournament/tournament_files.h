// The tournament's files under its output directory, written atomically
// (a temporary file renamed over the old one, so a reader or a resume never
// sees half a file):
//   state.json                the tournament state (referee/tournament/tournament_json.h): --resume reads it
//   pools.md, pools.json      the pool tables
//   bracket.md, bracket.json  the knockout bracket (and placings when known)
//   report.md                 all of it in one page
//   matches/<id>.json         each match's result, forfeits too
//   matches/<id>.logs/        the match's process logs and its referee's own result
//   matches/<id>.try<K>.*     the result and logs of a failed try K
// Errors come back as Status naming the file; nothing here is threaded.
#pragma once

#include <string>

#include "common/core/status.h"
#include "referee/tournament/tournament.h"

namespace legged::referee {

struct TournamentFiles {
  std::string out;  // the output directory

  std::string state_path() const { return out + "/state.json"; }
  std::string matches_dir() const { return out + "/matches"; }
  // matches/<id><ext>, e.g. ext ".json", ".logs", ".jsonl".
  std::string match_path(const std::string& id, const std::string& ext) const;
  // Where the match's referee writes its own result (the tournament then
  // writes matches/<id>.json from it).
  std::string referee_result_path(const std::string& id) const;
};

// Takes the output directory for this process (an exclusive lock on
// DIR/referee.lock, held until the process ends): a second tournament
// referee on the same directory is refused instead of writing over the
// first one's files.
Status lock_output(const TournamentFiles& files);

// Writes `text` to `path` atomically.
Status write_file_atomically(const std::string& path, const std::string& text);

// The state and every table and report, from `t`.
Status save_tournament(const TournamentFiles& files, const tournament::Tournament& t);

// The tournament to go on with: the saved state when `resume` and there is
// one (refused when its seed, half or teams differ from `def`), else a new
// draw of `def`. *resumed tells which.
Expected<tournament::Tournament> open_tournament(const TournamentFiles& files, const tournament::TournamentDef& def,
                                                 const std::string& def_path, bool resume, bool* resumed);

// Writes matches/<id>.json for every forfeit (recorded from the config,
// never played).
Status write_forfeits(const TournamentFiles& files, const tournament::Tournament& t);

// Moves a failed try's result and logs aside as <id>.try<K>.*, so the next
// try starts clean and nothing of the failed one is lost.
void keep_failed_try(const TournamentFiles& files, const std::string& id, int k);

// The matches with a result that were played (forfeits excluded).
int played_count(const tournament::Tournament& t);
// The matches to play (forfeits excluded).
int playable_count(const tournament::Tournament& t);

}  // namespace legged::referee
