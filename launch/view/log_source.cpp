#include "launch/view/log_source.h"

#include <fstream>
#include <map>

namespace legged::launch::view {

namespace {

const std::map<std::string, matchlog::RecordKind>& kinds() {
  static const std::map<std::string, matchlog::RecordKind> k = {
      {"meta", matchlog::RecordKind::kMeta},         {"truth", matchlog::RecordKind::kTruth},
      {"game_state", matchlog::RecordKind::kGameState}, {"event", matchlog::RecordKind::kEvent},
      {"robot_status", matchlog::RecordKind::kRobotStatus}};
  return k;
}

}  // namespace

// JSON lines: one record per line, its body with a "kind" field.
Expected<std::vector<matchlog::LogRecord>> load_match_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot read the file");
  std::vector<matchlog::LogRecord> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    nlohmann::json body = nlohmann::json::parse(line, nullptr, false);
    if (!body.is_object()) return Status::Error(path + ":" + std::to_string(number) + ": not a JSON object");
    auto kind = kinds().find(body.value("kind", std::string()));
    if (kind == kinds().end()) continue;  // a record kind this viewer does not draw
    matchlog::LogRecord r;
    r.kind = kind->second;
    body.erase("kind");
    r.tick = r.kind == matchlog::RecordKind::kGameState && body.contains("game") ? body["game"].value("tick", int64_t{0})
                                                                                 : body.value("tick", int64_t{0});
    r.body = std::move(body);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace legged::launch::view
