// `legged scenario FILE.yaml... [--junit OUT.xml] [--json]`: runs each
// scenario file (docs/scenarios.md) as one test over the real processes
// (a gated `legged match`, launch/scenario/scenario_driver.h), one after
// the other.
//
// Every file is read and checked before anything runs: a bad one is
// "error: FILE:LINE: what", exit 2. Then each runs; stderr gets one PASS or
// FAIL line per scenario (a failure with FILE:LINE, the tick, the step and
// expected/seen). A failed scenario keeps its match result and --log
// (WorldTruth every tick, GameState changes) under --out (default beside
// the --junit report); a passed one
// removes them unless --keep. --junit writes JUnit XML, --json prints one
// JSON object per scenario and, last, one for the suite; stdout carries
// nothing else (each match's own summary lines go to stderr).
// Exit: 0 all passed, 1 any failed, 2 bad input.
#pragma once

#include <string>
#include <vector>

#include "common/dds/security_settings.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct ScenarioOptions {
  std::vector<std::string> files;
  std::string junit_path;
  bool json = false;
  std::string out_dir;       // empty: scenario-results/ beside junit_path, else results/scenarios
  bool keep = false;
  bool verbose = false;
  int domain_id = -1;       // -1: one picked per scenario
  std::string config_dir;
  std::string dds_profile;
  std::string bin_dir;
  // --secure, --keys-dir: every match and the scenario's own participant run
  // with DDS-Security, the launcher as identity "scenario".
  dds::SecureOptions security;
};

void add_scenario_options(CLI::App& sub, ScenarioOptions& o);
int run_scenarios(ScenarioOptions o);

}  // namespace legged::launch
