#include "launch/scenario/scenario_report.h"

#include <cstdio>
#include <sstream>

#include "common/core/xml_text.h"

namespace legged::launch::scenario {

std::string failure_text(const ScenarioOutcome& o) {
  if (!o.failure) return "";
  const Failure& f = *o.failure;
  return o.file + ":" + std::to_string(f.line) + ": tick " + std::to_string(f.tick) + ": " + f.step + ": " +
         f.message;
}

nlohmann::json outcome_json(const ScenarioOutcome& o) {
  nlohmann::json j = {{"file", o.file},     {"name", o.name},           {"passed", o.passed},
                      {"wall_s", o.wall_s}, {"ticks", o.ticks},         {"steps_done", o.steps_done},
                      {"steps", o.steps},   {"match_exit_code", o.match_exit_code}};
  if (o.failure) {
    j["failure"] = {{"line", o.failure->line},
                    {"tick", o.failure->tick},
                    {"step", o.failure->step},
                    {"message", o.failure->message},
                    {"text", failure_text(o)}};
  }
  if (!o.result_path.empty()) j["result"] = o.result_path;
  if (!o.log_path.empty()) j["log"] = o.log_path;
  return j;
}

std::string junit_xml(const std::string& suite, const std::vector<ScenarioOutcome>& outcomes) {
  int failures = 0;
  double total_s = 0.0;
  for (const auto& o : outcomes) {
    failures += o.passed ? 0 : 1;
    total_s += o.wall_s;
  }
  std::ostringstream x;
  char t[32];
  std::snprintf(t, sizeof t, "%.3f", total_s);
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"" << xml_escape(suite) << "\" tests=\"" << outcomes.size() << "\" failures=\"" << failures
    << "\" time=\"" << t << "\">\n";
  x << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << outcomes.size() << "\" failures=\""
    << failures << "\" errors=\"0\" skipped=\"0\" time=\"" << t << "\">\n";
  for (const auto& o : outcomes) {
    std::snprintf(t, sizeof t, "%.3f", o.wall_s);
    x << "    <testcase classname=\"" << xml_escape(o.file) << "\" name=\"" << xml_escape(o.name) << "\" time=\"" << t
      << "\"";
    if (o.passed) {
      x << "/>\n";
      continue;
    }
    x << ">\n";
    const std::string text = failure_text(o);
    x << "      <failure message=\"" << xml_escape(text) << "\" type=\"assertion\">" << xml_escape(text);
    if (!o.result_path.empty()) x << "\nresult: " << xml_escape(o.result_path);
    if (!o.log_path.empty()) x << "\nlog: " << xml_escape(o.log_path);
    x << "</failure>\n";
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace legged::launch::scenario
