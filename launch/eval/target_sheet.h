// The targets an evaluation tool states, judged in one place: every tool
// prints them the same way, reports them the same way in --json, and exits
// 1 when one is missed (0 when all are met), unless --no-targets asked it
// only to report (DESIGN section 9: exit 1 for a failed run).
//
// A target is a measured figure against a limit. A figure that could not be
// measured (no sample: say, no beacon in any frame) is missed, never met.
// Not thread-safe; a tool builds one sheet after its run.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace legged::launch {

enum class TargetBound {
  kAtLeast,  // value >= limit
  kAtMost,   // value <= limit
  kBelow,    // value < limit
  kWithin,   // |value - limit| <= tolerance_fraction * |limit|
};

enum class TargetUnit { kFraction, kCentimetres, kSeconds, kCmPerMinute, kCount };

struct Target {
  std::string key;              // the --json key, e.g. "ball_recall_full_light"
  std::optional<double> value;  // nullopt: not measured (missed)
  TargetBound bound = TargetBound::kAtLeast;
  double limit = 0.0;
  double tolerance_fraction = 0.0;  // kWithin only
  TargetUnit unit = TargetUnit::kFraction;
  std::string note;             // printed after the verdict, e.g. "over 12 runs"

  bool met() const;
};

class TargetSheet {
 public:
  void add(Target t) { targets_.push_back(std::move(t)); }
  bool empty() const { return targets_.empty(); }
  bool all_met() const;
  const std::vector<Target>& targets() const { return targets_; }

  // One line a target: key, value, bound, limit, "met" or "NOT MET", note;
  // "(no targets judged: why)" when empty.
  void print(std::FILE* out, const std::string& why_empty = "") const;
  // {key: {"value" (null if not measured), "bound" (">=", "<=", "<",
  // "within"), "limit", "tolerance_fraction" (within only), "met"}}.
  nlohmann::json json() const;
  // 0 when all are met or when `judge` is false (--no-targets); else 1.
  int exit_code(bool judge) const;

 private:
  std::vector<Target> targets_;
};

// How every evaluation command reports: a table on stdout, then with
// --json one JSON object as the last line of stdout; --no-targets reports
// without judging (exit 0 whatever the targets).
struct ReportOptions {
  bool json = false;
  bool no_targets = false;
};

// Registers --json and, for a command that states targets, --no-targets.
void add_report_options(CLI::App& sub, ReportOptions* report, bool states_targets = true);

// The end of every evaluation command's run, after its table and
// targets.print(): `summary` gains "targets" (targets.json()) and is
// printed as one line when report.json; returns
// targets.exit_code(!report.no_targets).
int finish_report(const TargetSheet& targets, nlohmann::json summary, const ReportOptions& report);

}  // namespace legged::launch
