// `legged tournament --view`: the tournament's page on the view server
// (launch/view/view_server.h), plugged in through its page and HTTP
// registration, nothing of the server changed:
//   GET /tournament       the page (view-web/tournament.html, .js, .css):
//                         the four pool tables, the knockout tree, the
//                         matches being played with their live score
//   GET /api/tournament   the newest TournamentState as JSON ({} before the first)
//   GET /api/replay?match=ID  starts (once) `legged view <the match's log>`
//                         on a port of its own, waits until it listens and
//                         answers {"port": P}; 404 {"error"} when the match
//                         is not finished or has no log
//   GET /api/live?match=ID    the same with `legged view --domain D` for a
//                         match being played
// The replay and live views are the match view's own (`legged view`), one
// process per match asked for, bound like this server; all are stopped
// when the page is destroyed.
//
// Threading: update() from the launcher's thread; the handlers from the
// server's worker threads; one mutex guards the state and the views.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "common/core/status.h"
#include "launch/child_processes.h"
#include "launch/view/view_options.h"
#include "launch/view/view_server.h"
#include "tournament.h"

namespace legged::launch {

struct TournamentPageDef {
  view::ViewServeOptions serve;
  std::string web_dir;      // view-web/ of the build
  std::string legged_path;  // the `legged` that serves a match's view
  std::string config_dir;
  std::string dds_profile;
  std::string logs_dir;     // where the match views' own output goes
};

class TournamentPage {
 public:
  static Expected<std::unique_ptr<TournamentPage>> start(const TournamentPageDef& def);
  ~TournamentPage();

  void update(const msg::TournamentState& state);
  // http://ADDRESS:PORT/tournament
  std::string url() const;

 private:
  explicit TournamentPage(TournamentPageDef def) : def_(std::move(def)) {}
  view::HttpReply state_reply();
  view::HttpReply view_reply(const std::string& query, bool live);

  TournamentPageDef def_;
  std::unique_ptr<view::ViewServer> server_;
  std::mutex mu_;
  std::optional<msg::TournamentState> state_;
  ChildProcesses views_;                  // one `legged view` per match asked for
  std::map<std::string, int> view_ports_;  // by "replay:ID" / "live:ID:attempt"
};

// The state as the page reads it (status names: waiting, scheduled,
// playing, finished, forfeit).
std::string tournament_state_json(const msg::TournamentState& s);

}  // namespace legged::launch
