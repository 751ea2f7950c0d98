#include "teamcomm/refusal_log.h"

namespace legged::teamcomm {

bool RefusalLog::note(const std::string& cause) {
  ++total_;
  const int64_t n = ++counts_[cause];
  auto next = next_logged_.try_emplace(cause, 1).first;
  if (n < next->second) return false;
  next->second = next->second < 10 ? 10 : next->second * 10;
  return true;
}

int64_t RefusalLog::count(const std::string& cause) const {
  const auto it = counts_.find(cause);
  return it == counts_.end() ? 0 : it->second;
}

}  // namespace legged::teamcomm
