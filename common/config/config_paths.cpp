#include "common/config/config_paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace legged {

#ifndef LEGGED_SOURCE_DIR
#define LEGGED_SOURCE_DIR "."
#endif

std::string config_dir(const std::string& override_dir) {
  if (!override_dir.empty()) return override_dir;
  if (const char* env = std::getenv("LEGGED_CONFIG_DIR"); env && *env) return env;
  return std::string(LEGGED_SOURCE_DIR) + "/configs";
}

std::vector<std::string> known_team_names(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/teams", ec)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Expected<std::string> team_config_path(const std::string& dir, const std::string& team_name) {
  const bool plain = !team_name.empty() && std::all_of(team_name.begin(), team_name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  const std::string path = dir + "/teams/" + team_name + ".yaml";
  if (plain && std::filesystem::exists(path)) return path;
  std::string known;
  for (const auto& n : known_team_names(dir)) known += (known.empty() ? "" : ", ") + n;
  return Status::Error("team '" + team_name + "': unknown team (known: " + known + ")");
}

}  // namespace legged
