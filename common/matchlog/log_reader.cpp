#include "common/matchlog/log_reader.h"

#include "common/matchlog/jsonl_log.h"
#include "common/matchlog/log_writer.h"
#include "common/matchlog/mcap_reader.h"

namespace legged::matchlog {

Expected<std::vector<LogRecord>> read_log(const std::string& path) {
  auto format = log_format_of(path);
  if (!format) return format.status();
  return *format == LogFormat::kMcap ? read_mcap_log(path) : read_json_lines_log(path);
}

}  // namespace legged::matchlog
