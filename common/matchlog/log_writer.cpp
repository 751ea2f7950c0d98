#include "common/matchlog/log_writer.h"

#include <filesystem>

#include "common/matchlog/jsonl_log.h"
#include "common/matchlog/mcap_writer.h"

namespace legged::matchlog {

Expected<LogFormat> log_format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".mcap") return LogFormat::kMcap;
  if (ext == ".jsonl") return LogFormat::kJsonLines;
  return Status::Error("--log: " + path + ": unknown log format (use .mcap or .jsonl)");
}

Expected<std::unique_ptr<LogWriter>> open_log_writer(const std::string& path) {
  auto format = log_format_of(path);
  if (!format) return format.status();
  const auto dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (*format == LogFormat::kMcap) return McapWriter::create(path);
  return JsonLinesWriter::create(path);
}

}  // namespace legged::matchlog
