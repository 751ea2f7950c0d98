// Writing a match log: one record after another, in tick order, into a file
// whose format its name chooses (".jsonl": JSON lines, ".mcap": MCAP).
//
//   auto w = open_log_writer("match.mcap");   // an error for another extension
//   (*w)->write(record); ...; (*w)->close();
//
// Records must come with non-decreasing ticks (LogRecord::tick). A write
// error is kept: write() and close() report it, the first one wins. A
// writer destroyed without close() closes itself and drops the status.
// Ownership: the caller owns the writer; it owns its file. Not thread-safe.
#pragma once

#include <memory>
#include <string>

#include "common/core/status.h"
#include "common/matchlog/log_record.h"

namespace legged::matchlog {

enum class LogFormat { kJsonLines, kMcap };

// The format a log file name asks for, by its extension; an error
// ("--log: FILE: unknown log format (use .mcap or .jsonl)") otherwise.
Expected<LogFormat> log_format_of(const std::string& path);

class LogWriter {
 public:
  virtual ~LogWriter() = default;
  virtual Status write(const LogRecord& record) = 0;
  // Finishes the file (for MCAP: the last chunk, the summary, the footer).
  // Further writes are errors.
  virtual Status close() = 0;
};

// Creates (or truncates) `path` and its parent directories.
Expected<std::unique_ptr<LogWriter>> open_log_writer(const std::string& path);

}  // namespace legged::matchlog
