// Running the project's real binaries from integration tests: with a
// timeout (a hung process fails the test instead of hanging it), capturing
// stdout and stderr, and picking DDS domain ids no other test uses.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace legged::itest {

struct RunResult {
  int exit_code = -1;      // 128+signal when killed; -2 when timed out
  std::string out;
  std::string err;
};

// Runs bin/<argv[0]> with the rest of argv.
RunResult run_binary(const std::vector<std::string>& argv, std::chrono::seconds timeout);

// Starts bin/<argv[0]> in the background; stdout/stderr go to `log_path`.
pid_t start_binary(const std::vector<std::string>& argv, const std::string& log_path);
// Waits for pid up to timeout; exit code, or -2 on timeout (then kills it).
int wait_pid(pid_t pid, std::chrono::seconds timeout);

// A domain id for this test process: distinct per `slot` (0..9) and per
// test run, within 0..232.
int test_domain(int slot);

// A fresh empty directory under the test temp dir.
std::string fresh_dir(const std::string& name);

nlohmann::json read_json(const std::string& path);
std::vector<nlohmann::json> read_json_lines(const std::string& path);

// Expects a refusal of bad input: exit code 2 and stderr starting with
// "error: " and containing `message`.
void expect_bad_input(const RunResult& r, const std::string& message);

// Process ids whose parent is `parent`.
std::vector<pid_t> children_of(pid_t parent);
bool pid_alive(pid_t pid);

}  // namespace legged::itest
