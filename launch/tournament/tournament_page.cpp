#include "launch/tournament/tournament_page.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

namespace legged::launch {

using nlohmann::json;

namespace {

const char* status_name(msg::TournamentMatchStatus s) {
  switch (s) {
    case msg::MATCH_STATUS_WAITING:
      return "waiting";
    case msg::MATCH_STATUS_SCHEDULED:
      return "scheduled";
    case msg::MATCH_STATUS_PLAYING:
      return "playing";
    case msg::MATCH_STATUS_FINISHED:
      return "finished";
    case msg::MATCH_STATUS_FORFEIT:
      return "forfeit";
  }
  return "waiting";
}

// The value of `key` in a query string "a=1&match=qf-1" (no decoding: ids
// are [a-z0-9-]).
std::string query_value(const std::string& query, const std::string& key) {
  size_t at = 0;
  while (at <= query.size()) {
    const size_t end = query.find('&', at);
    const std::string part = query.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (part.rfind(key + "=", 0) == 0) return part.substr(key.size() + 1);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return "";
}

view::HttpReply error_reply(int status, const std::string& why) {
  return {status, "application/json", json{{"error", why}}.dump()};
}

// A TCP port free on `address` now (the kernel's pick for port 0).
std::optional<int> free_port(const std::string& address) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return std::nullopt;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = 0;
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::optional<int> port;
  socklen_t len = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  close(fd);
  return port;
}

bool accepts(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

}  // namespace

std::string tournament_state_json(const msg::TournamentState& s) {
  json pools = json::array();
  for (const auto& p : s.pools()) {
    json rows = json::array();
    for (const auto& r : p.rows()) {
      rows.push_back({{"team", r.team().to_string()},
                      {"played", r.played()},
                      {"won", r.won()},
                      {"drawn", r.drawn()},
                      {"lost", r.lost()},
                      {"goals_for", r.goals_for()},
                      {"goals_against", r.goals_against()},
                      {"points", r.points()}});
    }
    pools.push_back({{"name", p.name().to_string()}, {"complete", p.complete()}, {"rows", rows}});
  }
  json matches = json::array();
  for (const auto& m : s.matches()) {
    if (m.id().to_string().empty()) continue;
    matches.push_back({{"id", m.id().to_string()},
                       {"stage", m.stage().to_string()},
                       {"home", m.home_team().to_string()},
                       {"away", m.away_team().to_string()},
                       {"status", status_name(m.status())},
                       {"domain", m.domain()},
                       {"attempt", m.attempt()},
                       {"home_goals", m.home_goals()},
                       {"away_goals", m.away_goals()},
                       {"half", m.half()},
                       {"half_remaining_s", m.half_remaining_s()},
                       {"tick", m.tick()},
                       {"has_shootout", m.has_shootout()},
                       {"shootout_home", m.shootout_home()},
                       {"shootout_away", m.shootout_away()},
                       {"winner", m.winner().to_string()},
                       {"result_path", m.result_path().to_string()},
                       {"log_path", m.log_path().to_string()}});
  }
  return json{{"revision", s.revision()},
              {"name", s.name().to_string()},
              {"display_name", s.display_name().to_string()},
              {"seed", s.seed()},
              {"half_s", s.half_s()},
              {"finished", s.finished()},
              {"failed", s.failed()},
              {"failure", s.failure().to_string()},
              {"champion", s.champion().to_string()},
              {"runner_up", s.runner_up().to_string()},
              {"third", s.third().to_string()},
              {"fourth", s.fourth().to_string()},
              {"pools", pools},
              {"matches", matches}}
      .dump();
}

Expected<std::unique_ptr<TournamentPage>> TournamentPage::start(const TournamentPageDef& def) {
  if (!std::filesystem::is_regular_file(def.web_dir + "/tournament.html")) {
    return Status::Error("--view: " + def.web_dir + "/tournament.html: no such file (is the build complete?)");
  }
  std::unique_ptr<TournamentPage> page(new TournamentPage(def));
  view::ViewServerOptions so;
  so.bind_address = def.serve.bind_address;
  so.port = def.serve.port;
  so.web_dir = def.web_dir;
  auto server = view::ViewServer::start(so);
  if (!server) return server.status();
  page->server_ = std::move(*server);
  TournamentPage* self = page.get();
  page->server_->add_page("/tournament", "tournament.html");
  page->server_->add_http("/api/tournament", [self](const std::string&) { return self->state_reply(); });
  page->server_->add_http("/api/replay", [self](const std::string& q) { return self->view_reply(q, false); });
  page->server_->add_http("/api/live", [self](const std::string& q) { return self->view_reply(q, true); });
  return page;
}

TournamentPage::~TournamentPage() {
  server_.reset();  // no handler runs after this
  views_.stop_all();
}

void TournamentPage::update(const msg::TournamentState& state) {
  std::lock_guard<std::mutex> lock(mu_);
  state_ = state;
}

std::string TournamentPage::url() const { return server_->url() + "tournament"; }

view::HttpReply TournamentPage::state_reply() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!state_) return {200, "application/json", "{}"};
  return {200, "application/json", tournament_state_json(*state_)};
}

view::HttpReply TournamentPage::view_reply(const std::string& query, bool live) {
  const std::string id = query_value(query, "match");
  std::unique_lock<std::mutex> lock(mu_);
  if (!state_) return error_reply(404, "no tournament state yet");
  const msg::TournamentMatch* match = nullptr;
  for (const auto& m : state_->matches()) {
    if (!id.empty() && m.id().to_string() == id) match = &m;
  }
  if (!match) return error_reply(404, "no match '" + id + "'");
  std::vector<std::string> argv{def_.legged_path, "view"};
  std::string key;
  if (live) {
    if (match->status() != msg::MATCH_STATUS_PLAYING) return error_reply(404, id + " is not being played");
    key = "live:" + id + ":" + std::to_string(match->attempt());
    for (const std::string& a : {std::string("--domain"), std::to_string(match->domain())}) argv.push_back(a);
  } else {
    const std::string log = match->log_path().to_string();
    if (match->status() != msg::MATCH_STATUS_FINISHED) return error_reply(404, id + " is not finished");
    if (log.empty() || !std::filesystem::exists(log)) {
      return error_reply(404, id + " has no match log (play the tournament with --match-logs or --view)");
    }
    key = "replay:" + id;
    argv.push_back(log);
  }
  if (auto it = view_ports_.find(key); it != view_ports_.end() && views_.running(key)) {
    return {200, "application/json", json{{"port", it->second}}.dump()};
  }
  const auto port = free_port(def_.serve.bind_address);
  if (!port) return error_reply(500, "no free port for the match view");
  for (const std::string& a : {std::string("--view-port"), std::to_string(*port), std::string("--view-bind"),
                               def_.serve.bind_address, std::string("--config-dir"), def_.config_dir,
                               std::string("--dds-profile"), def_.dds_profile}) {
    argv.push_back(a);
  }
  std::string log_name = key;
  for (char& c : log_name) c = c == ':' ? '-' : c;
  if (Status s = views_.spawn(key, argv, def_.logs_dir + "/view-" + log_name + ".log"); !s.ok()) {
    return error_reply(500, s.message());
  }
  view_ports_[key] = *port;
  lock.unlock();
  // Answered once the match view listens (loading a long log takes a moment).
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    if (accepts(*port)) return {200, "application/json", json{{"port", *port}}.dump()};
    {
      std::lock_guard<std::mutex> relock(mu_);
      views_.poll();
      if (!views_.running(key)) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return error_reply(500, "the match view of " + id + " did not start (see " + def_.logs_dir + ")");
}

}  // namespace legged::launch
