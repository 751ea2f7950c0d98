// How the world process opens its --journal (worldsim/app/world_node.cpp):
// the MatchHeader of a run, and either a new journal or, with --resume, the
// journal rebuilt into the run's World (worldsim/journal/world_journal.h).
//
// A journal with no whole record yet (the world was killed while creating
// it) is resumed by starting afresh: nothing was journaled. Errors are
// "<path>: ..." messages, the caller prefixes the option.
//
// Not thread-safe: called once, before the world loop starts.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/core/status.h"
#include "worldsim/app/world_node.h"
#include "worldsim/journal/world_journal.h"

namespace legged::worldsim {

// The header naming this run's match: seed, camera mode and image camera,
// legs, robots, and a hash of config_dir's field.yaml and robot.yaml.
MatchHeader match_header(const WorldNodeOptions& options);

struct OpenedJournal {
  std::unique_ptr<WorldJournalWriter> writer;
  std::optional<ReplayedJournal> replayed;  // --resume of a journal with a header
  bool torn_tail = false;                   // the resumed journal's torn tail was cut
  double replay_ms = 0.0;
};

// Without `resume`: creates `path` with `header`. With it: reads `path`,
// replays it into `world` (fresh), calling `before_tick` as replay_journal
// does, and opens it to append after its last whole record.
Expected<OpenedJournal> open_node_journal(const std::string& path, bool resume, const MatchHeader& header,
                                          World* world,
                                          const std::function<void(const World&, const TickInputs&)>& before_tick);

}  // namespace legged::worldsim
