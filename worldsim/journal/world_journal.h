// The world's journal (worldsim --journal FILE [--resume]): writing one
// record per tick, write-ahead, and rebuilding a World by replaying them
// (DESIGN section 11; the record format: worldsim/journal/tick_record.h;
// which tick a record stands for: worldsim/journal/tick_inputs.h).
//
// Write-ahead contract: WorldJournalWriter::write(inputs of tick t) returns
// only after the record reached the kernel (common/journal/journal.h's
// flush()); the live loop calls it after collecting tick t's commands and
// controls and before it steps or publishes anything of tick t+1. So every
// output the peers have seen of tick t+1 or later follows from journaled
// inputs, and a journal whose last record is tick L resumes at tick L+1,
// whose outputs the world publishes again.
//
// Replay: replay_journal() applies every tick record through apply_tick(),
// the function the live loop steps with, so the rebuilt World is
// bit-identical to the one that wrote the journal, and returns the loop's
// state after the last record. It renders nothing: a caller whose outputs
// keep history across ticks (the image camera's motion blur keeps each
// robot's previous head pan) passes `before_tick`, called with the world
// as it stood when tick t's frames were rendered (before tick t's controls).
//
// Ownership: the writer owns its file. Not thread-safe: one thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/core/status.h"
#include "common/journal/journal.h"
#include "worldsim/journal/tick_inputs.h"
#include "worldsim/journal/tick_record.h"

namespace legged::worldsim {

class WorldJournalWriter {
 public:
  // Creates (truncates) `path` with `header` as its first record, flushed.
  static Expected<std::unique_ptr<WorldJournalWriter>> create(const std::string& path, const MatchHeader& header);
  // Goes on after the last valid record of `contents` (read from `path`),
  // cutting a torn tail; `codec` is the replay's (replay_journal's
  // ReplayedJournal::codec), so the packing goes on from the same values.
  static Expected<std::unique_ptr<WorldJournalWriter>> append_to(const std::string& path,
                                                                 const journal::Contents& contents,
                                                                 const CommandCodec& codec);

  // Appends tick record `inputs` and flushes it (write-ahead).
  Status write(const TickInputs& inputs);
  uint64_t bytes_written() const { return file_->bytes_written(); }

 private:
  WorldJournalWriter(std::unique_ptr<journal::Writer> file, const CommandCodec& codec)
      : file_(std::move(file)), codec_(codec) {}
  std::unique_ptr<journal::Writer> file_;
  CommandCodec codec_;
};

struct ReplayedJournal {
  MatchHeader header;
  LoopState state;                  // after the last tick record
  std::optional<int64_t> last_tick;  // none: the journal holds only its header
  CommandCodec codec;                // the packing's values after the last record
  int64_t tick_records = 0;
  // The tick the world goes on at: last_tick + 1 (0 with only a prelude);
  // meaningless without a tick record.
  int64_t next_tick() const { return last_tick ? *last_tick + 1 : 0; }
};

// Replays `contents` into `world`, which must be freshly built from the
// run's WorldDef (tick 0, nothing applied). Errors ("<path>: ..."): the
// first record is not a worldsim header; the header names another match
// than `run` (header_mismatch()); a record is malformed, of an unknown type,
// out of tick order, or follows the END.
Expected<ReplayedJournal> replay_journal(const std::string& path, const journal::Contents& contents,
                                         const MatchHeader& run, World* world,
                                         const std::function<void(const World&, const TickInputs&)>& before_tick = {});

}  // namespace legged::worldsim
