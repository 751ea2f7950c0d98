// Reading a match log of either format back, chosen by the file's
// extension as the writer chose it (log_writer.h): every record in the
// order written. Errors are values: an unknown extension, a file that
// cannot be read, a damaged or truncated one (jsonl_log.h, mcap_reader.h).
#pragma once

#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/matchlog/log_record.h"

namespace legged::matchlog {

Expected<std::vector<LogRecord>> read_log(const std::string& path);

}  // namespace legged::matchlog
