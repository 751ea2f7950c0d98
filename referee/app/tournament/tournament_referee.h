// `referee --tournament FILE`: the tournament referee. It owns a whole
// tournament (configs/tournaments/): holds the state machine
// (referee/tournament/tournament.h), referees every match itself, one
// match referee per match (fixture_referee.h: the single-match referee, so a
// match's result and truth_hash are `legged match`'s of the same seed,
// teams, half and camera) on the match's own domain, --jobs at once, each
// with its own participant; settles knockout draws by a shoot-out; writes
// every file (tournament_files.h) atomically; and publishes the
// tournament's state (TournamentState, idl/tournament.idl) on its own
// domain (--domain).
//
// Scheduling: the playable matches (Tournament::next_matches(), schedule
// order) go to free match slots, slot k on domain domain_base + k. A slot
// is free again once its match's referee has ended. The world and the
// robots of a scheduled match are not the referee's: its launcher starts
// them on the match's domain as the TournamentState says (the protocol is
// in idl/tournament.idl). A match whose referee fails (no world within
// 60 s, a world silent for --peer-timeout-s, no finished result) is played
// again from its seed with the next attempt, up to --match-tries plays;
// the failed try's files are kept as matches/<id>.try<K>.*.
//
// Publication: a new revision whenever a match is scheduled, starts or
// ends, and at most 5 a second while live scores and clocks move; nothing
// while nothing changes (a reader that joins late gets the newest revision
// from the writer's history: transient local, keep last 1). The last one
// says finished (or failed) and stays readable for about a second before
// the process ends.
//
// Exit codes: 0 the tournament finished, 1 it failed or was interrupted
// (the state so far is saved; --resume goes on), 2 bad input (nothing is
// played).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/dds/process_options.h"

namespace legged::referee {

struct TournamentRefereeOptions : dds::ProcessOptions {  // domain_id: the tournament's
  std::string tournament_path;
  int jobs = 1;
  std::optional<double> half_s;          // default: the tournament's
  std::optional<uint64_t> tournament_seed;  // default: the tournament's
  std::string out_dir;                   // default results/tournament-<name>-seed<N>
  bool resume = false;
  int domain_base = -1;                  // -1: the tournament's domain + 1
  std::string rules_path;                // default <config_dir>/rules/robocup2000.yaml
  std::string camera_mode = "image";     // recorded in each result (the launcher's worlds use it)
  double kick_s = 15.0;                  // PLAYING time of one penalty kick
  int match_tries = 2;
  std::string log_ext;                   // ".jsonl" or ".mcap": write matches/<id><ext>; empty: none
};

inline constexpr int kMaxTournamentJobs = 16;
inline constexpr int kMaxMatchTries = 10;

int run_tournament_referee(TournamentRefereeOptions options);

}  // namespace legged::referee
