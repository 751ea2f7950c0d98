// Command-line conventions shared by every tool (DESIGN section 9):
// --help explains; a bad value is reported on stderr as
// "error: <where>: <what>" with exit code 2; a failed run exits 1.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

#include "common/core/status.h"

namespace legged::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

// Parses argv. Returns an exit code when the program should stop now
// (after --help: 0; after a parse error: 2, message printed), else nullopt.
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return kExitBadInput;
  }
  return std::nullopt;
}

// Prints "error: <message>" for a Status and returns `code`.
inline int fail(const Status& s, int code = kExitBadInput) {
  std::fprintf(stderr, "error: %s\n", s.message().c_str());
  return code;
}
inline int fail(const std::string& message, int code = kExitBadInput) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return code;
}

}  // namespace legged::cli
