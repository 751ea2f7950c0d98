// The launcher's view of a tournament: a read-only participant on the
// tournament's domain holding the newest TournamentState (idl/tournament.idl;
// transient local, so it gets the state in force however late it joins).
// Threading: one thread calls poll() and latest().
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "common/core/status.h"
#include "tournament.h"

namespace legged::launch {

class TournamentWatch {
 public:
  static Expected<std::unique_ptr<TournamentWatch>> create(int domain_id, const std::string& dds_profile);
  ~TournamentWatch();

  // Takes what arrived; true when a newer revision came.
  bool poll();
  // Waits up to `timeout_ms` for a sample, then poll()s.
  bool wait_and_poll(int timeout_ms);
  // The newest state seen (by revision); none before the first.
  const std::optional<msg::TournamentState>& latest() const { return latest_; }

 private:
  struct Impl;
  TournamentWatch();
  std::unique_ptr<Impl> impl_;
  std::optional<msg::TournamentState> latest_;
};

}  // namespace legged::launch
