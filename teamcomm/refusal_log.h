// Rate limit for the log lines of refused team messages: a robot that is fed
// garbage says so once per cause, then again only at the 10th, 100th, 1000th
// ... sample of the same cause (with the count), so a flood of bad samples
// cannot flood the log. Pure: no clock, no I/O.
//
// REQUIRES: a short fixed phrase per kind of fault as the cause.
// PROVIDES: note(cause) -> whether to log this occurrence; counts per cause.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace legged::teamcomm {

class RefusalLog {
 public:
  // Counts one occurrence of `cause`; true when this one is to be logged.
  bool note(const std::string& cause);
  int64_t count(const std::string& cause) const;
  int64_t total() const { return total_; }
  const std::map<std::string, int64_t>& counts() const { return counts_; }

 private:
  std::map<std::string, int64_t> counts_;
  std::map<std::string, int64_t> next_logged_;
  int64_t total_ = 0;
};

}  // namespace legged::teamcomm
