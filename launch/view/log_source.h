// Where the replay gets a match log's records from: a .jsonl or .mcap file
// as common/matchlog writes it.
//
// Errors: a file that cannot be read or parsed is an error value naming the
// file (and the line, for JSON lines).
#pragma once

#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/matchlog/log_record.h"

namespace legged::launch::view {

Expected<std::vector<matchlog::LogRecord>> load_match_log(const std::string& path);

}  // namespace legged::launch::view
