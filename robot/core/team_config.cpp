#include "robot/core/team_config.h"

#include <filesystem>

#include "common/config/config_reader.h"

namespace legged {

Expected<TeamConfig> TeamConfig::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  TeamConfig t;
  t.name = std::filesystem::path(path).stem().string();
  ConfigMap root = file->root();
  root.required("display_name", &t.display_name);
  read_config(root.child("walk"), std::filesystem::path(path).parent_path().string(), &t.walk);
  read_config(root.child("behaviour"), &t.behaviour);
  ConfigMap simple = root.child("simple_behaviour");
  if (t.behaviour.kind == BehaviourKind::kSimple) {
    read_config(std::move(simple), &t.simple);
  } else {
    for (const std::string& key : simple.keys()) {
      simple.fail(key, "read only by the simple behaviour (behaviour.kind is seed)");
    }
  }
  read_config(root.child("localisation"), &t.localisation);
  read_config(root.child("teamcomm"), &t.teamcomm);
  read_config(root.child("reaction"), &t.reaction);
  Status s = root.finish();
  if (!s.ok()) return s;
  return t;
}

}  // namespace legged
