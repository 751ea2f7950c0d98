// Judging and printing a tool's targets (contract in target_sheet.h).
#include "launch/eval/target_sheet.h"

#include <CLI/CLI.hpp>
#include <cmath>

#include "common/cli/cli_support.h"

namespace legged::launch {
namespace {

const char* bound_text(TargetBound b) {
  switch (b) {
    case TargetBound::kAtLeast:
      return ">=";
    case TargetBound::kAtMost:
      return "<=";
    case TargetBound::kBelow:
      return "<";
    case TargetBound::kWithin:
      return "within";
  }
  return "?";
}

std::string figure(double v, TargetUnit unit) {
  char buf[48];
  switch (unit) {
    case TargetUnit::kFraction:
      std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * v);
      break;
    case TargetUnit::kCentimetres:
      std::snprintf(buf, sizeof buf, "%.1f cm", v);
      break;
    case TargetUnit::kSeconds:
      std::snprintf(buf, sizeof buf, "%.1f s", v);
      break;
    case TargetUnit::kCmPerMinute:
      std::snprintf(buf, sizeof buf, "%.0f cm/min", v);
      break;
    case TargetUnit::kCount:
      std::snprintf(buf, sizeof buf, "%.0f", v);
      break;
  }
  return buf;
}

}  // namespace

bool Target::met() const {
  if (!value || !std::isfinite(*value)) return false;
  switch (bound) {
    case TargetBound::kAtLeast:
      return *value >= limit;
    case TargetBound::kAtMost:
      return *value <= limit;
    case TargetBound::kBelow:
      return *value < limit;
    case TargetBound::kWithin:
      return std::abs(*value - limit) <= tolerance_fraction * std::abs(limit);
  }
  return false;
}

bool TargetSheet::all_met() const {
  for (const Target& t : targets_) {
    if (!t.met()) return false;
  }
  return true;
}

void TargetSheet::print(std::FILE* out, const std::string& why_empty) const {
  std::fprintf(out, "targets:\n");
  if (targets_.empty()) {
    std::fprintf(out, "  (no targets judged%s%s)\n", why_empty.empty() ? "" : ": ", why_empty.c_str());
    return;
  }
  for (const Target& t : targets_) {
    std::string limit = figure(t.limit, t.unit);
    if (t.bound == TargetBound::kWithin) {
      char buf[32];
      std::snprintf(buf, sizeof buf, " +- %.0f %%", 100.0 * t.tolerance_fraction);
      limit += buf;
    }
    std::fprintf(out, "  %-46s %14s %-6s %-22s %s%s%s\n", t.key.c_str(),
                 t.value ? figure(*t.value, t.unit).c_str() : "not measured", bound_text(t.bound), limit.c_str(),
                 t.met() ? "met" : "NOT MET", t.note.empty() ? "" : "  ", t.note.c_str());
  }
}

nlohmann::json TargetSheet::json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const Target& t : targets_) {
    nlohmann::json e{{"value", t.value ? nlohmann::json(*t.value) : nlohmann::json()},
                     {"bound", bound_text(t.bound)},
                     {"limit", t.limit},
                     {"met", t.met()}};
    if (t.bound == TargetBound::kWithin) e["tolerance_fraction"] = t.tolerance_fraction;
    j[t.key] = e;
  }
  return j;
}

int TargetSheet::exit_code(bool judge) const { return !judge || all_met() ? cli::kExitOk : cli::kExitFailed; }

void add_report_options(CLI::App& sub, ReportOptions* report, bool states_targets) {
  sub.add_flag("--json", report->json, "print one JSON object as the last line of stdout");
  if (states_targets) {
    sub.add_flag("--no-targets", report->no_targets,
                 "report the figures without judging them: exit 0 whatever the targets");
  }
}

int finish_report(const TargetSheet& targets, nlohmann::json summary, const ReportOptions& report) {
  if (report.json) {
    summary["targets"] = targets.json();
    std::printf("%s\n", summary.dump().c_str());
  }
  return targets.exit_code(!report.no_targets);
}

}  // namespace legged::launch
