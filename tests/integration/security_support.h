// Helpers of the DDS-Security integration tests: a fresh key set made by
// `legged keys init`, text edits of files in it, and the probe's JSON.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/integration/process_runner.h"

namespace legged::itest {

// Runs `legged keys init --dir <dir>` plus `extra`; fails the test if it fails.
inline void make_keys(const std::string& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{"legged", "keys", "init", "--dir", dir};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = run_binary(argv, std::chrono::seconds(60));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

inline std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
}

// The loopback profile of the source tree.
inline std::string loopback_profile() { return std::string(LEGGED_SOURCE_DIR) + "/configs/dds/loopback.xml"; }

// The probe's one JSON line (security_probe.cpp).
inline nlohmann::json probe_json(const std::string& log_path) {
  std::ifstream f(log_path);
  std::string line, last;
  while (std::getline(f, line)) {
    if (!line.empty() && line[0] == '{') last = line;
  }
  return nlohmann::json::parse(last, nullptr, false);
}

}  // namespace legged::itest
