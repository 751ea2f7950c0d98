#include "robot/vision/default_colour_table.h"

#include <cstdlib>
#include <filesystem>

namespace legged::robot::vision {

#ifndef LEGGED_DEFAULT_COLOUR_TABLE
#define LEGGED_DEFAULT_COLOUR_TABLE "colour/default.lct"
#endif

std::string default_colour_table_path() {
  if (const char* env = std::getenv("LEGGED_COLOUR_TABLE"); env && *env) return env;
  return LEGGED_DEFAULT_COLOUR_TABLE;
}

Expected<std::shared_ptr<const ColourTable>> load_colour_table(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return Status::Error(path + ": no such colour table (the build makes the default one with the "
                                "default_colour_table target; train your own with colour_trainer)");
  }
  auto table = ColourTable::load(path);
  if (!table) return table.status();
  return std::shared_ptr<const ColourTable>(std::make_shared<ColourTable>(std::move(*table)));
}

}  // namespace legged::robot::vision
