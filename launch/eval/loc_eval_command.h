// `legged loc-eval`: runs the localisation scenarios (loc_eval.h) for each
// localiser asked for, prints a table per scenario and localiser, and with
// --json one JSON object as the last line of stdout:
//   {"camera":"blobs|image","seed":N,"motion":"pwalk|thin","results":[{"localiser","scenario","mean_cm",
//    "p95_cm","heading_mean_deg", ... "kidnap_recovery_s" (kidnap only)}],
//    "targets":{key:{"value","bound","limit","met"}}}
// Targets, judged in image camera mode only (where they are stated): seed
// mean < 15 cm, MCL mean < 10 cm, both over the figure_eight, blocked and
// chase runs pooled by samples (the kidnap run's mean includes the time
// lost by design); MCL kidnap recovery < 5 s.
// Exit: 0 when every judged target is met (or with --no-targets), 1 when
// one is missed; errors "error: <where>: <what>" on stderr, exit 2.
// Progress on stderr, one line per run. --trace FILE writes the per-tick
// CSV of loc_eval.h's TraceRow (header line first).
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct LocEvalOptions {
  std::string localiser = "all";  // seed | mcl | dead_reckoning | all (seed, mcl, dead_reckoning)
  std::string scenario = "all";   // figure_eight | kidnap | blocked | chase | all
  uint64_t seed = 1;
  std::string camera = "blobs";              // blobs | image
  std::string colour_table;                  // image mode; empty: the build's default table
  std::string trace_path;                    // --trace FILE: per-tick CSV
  double chase_glance_every_s = 4.0;         // 0: no scripted glances
  std::string seed_improvements = "config";  // on | off | config (the team's localisation.seed_improvements)
  std::string team = "unsw";                 // whose walk the robots use
  std::string config_dir;
  ReportOptions report;
};

void add_loc_eval_options(CLI::App& sub, LocEvalOptions& o);
int run_loc_eval(LocEvalOptions o);

}  // namespace legged::launch
