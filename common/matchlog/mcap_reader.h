// Reading an MCAP match log back (the project's own reader, MCAP major
// version 0): every message on a record-kind channel, in file order, as a
// LogRecord (its tick from the log time, tick_of_log_time_ns).
//
// Checked: the magic at both ends, every record's length against the file,
// the Header first, a DataEnd before the Footer, chunk compression ("" or
// "zstd") and uncompressed size, every non-zero CRC (chunk, data section:
// every byte before the DataEnd record, summary), each message's channel
// and that its data is a JSON object. Channels whose topic is not a record
// kind are skipped; records the reader does not need (indexes, statistics,
// attachments, metadata, unknown opcodes) are stepped over. Any failure is
// an error "<path>: <what> (at byte N)", never a crash.
#pragma once

#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/matchlog/log_record.h"

namespace legged::matchlog {

Expected<std::vector<LogRecord>> read_mcap_log(const std::string& path);

// The same for the bytes of a whole file (`name` for the messages).
Expected<std::vector<LogRecord>> read_mcap_bytes(const std::string& bytes, const std::string& name);

}  // namespace legged::matchlog
