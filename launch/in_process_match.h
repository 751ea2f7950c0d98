// `legged match --in-process`: the same match, options and result file as
// the eight processes over DDS, played by the one lockstep engine in this
// process (engine/in_process_match.h). For the same seed and configs the
// score, events and truth_hash equal the DDS match's.
//
// The result has no processes, restarts or faults, "domain" null and
// "engine" "in-process" (a DDS match's says "processes").
#pragma once

#include <string>

#include "launch/match_command.h"

namespace legged::launch {

// Refuses what only processes have (--kill, --freeze, --chaos, --manual,
// --realtime): an error names the option.
Status check_in_process_options(const MatchOptions& o);

// Plays the match; `o` is validated (configs checked, config_dir resolved)
// and run_match has made the logs directory `referee_result` goes in.
// Returns the exit code: 0 finished, 1 the result could not be written.
int run_match_in_process(const MatchOptions& o, const std::string& home_display, const std::string& away_display,
                         const std::string& referee_result);

}  // namespace legged::launch
