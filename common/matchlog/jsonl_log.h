// The JSON-lines match log: one line per record, the record's body with a
// "kind" field (record_kind_name) added, e.g.
//   {"kind":"truth","tick":0,"sim_time_s":0.0,"ball":[0.0,0.0],...}
// Reading gives each record the tick of its body (log_record.h).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/matchlog/log_writer.h"

namespace legged::matchlog {

class JsonLinesWriter : public LogWriter {
 public:
  // Truncates `path`; an error when it cannot be written.
  static Expected<std::unique_ptr<LogWriter>> create(const std::string& path);
  ~JsonLinesWriter() override;

  Status write(const LogRecord& record) override;
  Status close() override;

 private:
  explicit JsonLinesWriter(std::string path);
  std::string path_;
  std::ofstream out_;
  bool closed_ = false;
};

// Every line of a JSON-lines log, in order; an error names the line that is
// not a JSON object with a known "kind".
Expected<std::vector<LogRecord>> read_json_lines_log(const std::string& path);

}  // namespace legged::matchlog
