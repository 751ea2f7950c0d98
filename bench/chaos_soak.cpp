// The chaos soak (docs/reliability.md): plays a series of matches with random
// kills (`legged match --chaos SEED:N`) and each one's undisturbed twin (the
// same match seed, no faults), and reports how the supervisor coped:
// matches finished, processes killed, restarts, how long a killed robot was
// away, and for every match where only the referee and/or the world were
// killed whether its truth_hash equals the twin's (a resumed referee or
// world must not change the match at all).
//
//   build/bin/chaos_soak [--matches 5] [--half 30] [--seed 1] [--kills 1] [--camera blobs]
//                        [--domain-base 190] [--out DIR] [--bin-dir DIR] [--timeout-s S] [--json]
//
// Match i (0-based) has match seed SEED+i and chaos seed SEED*1000+i; the
// matches are played one at a time on domain --domain-base (the twin on
// domain-base+1). Results and logs go under --out (default
// /tmp/legged-chaos-soak-<pid>/). A match that runs longer than --timeout-s
// (default 60 + 20 x half) is stopped and counts as not finished.
//
// Exit code: 0 when every chaos match finished (status "finished") and no
// referee/world kill changed truth_hash; 1 otherwise; 2 bad arguments. Robot
// losses that never returned, and finished matches whose launcher still
// exited 1 (a process had to be stopped after the final whistle), are
// counted in the summary.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Options {
  int matches = 5;
  double half_s = 30;
  uint64_t seed = 1;
  int kills = 1;
  std::string camera = "blobs";
  int domain_base = 190;
  std::string out;
  std::string bin_dir;
  double timeout_s = 0;  // 0: 60 + 20 x half
  bool json_out = false;
};

struct Run {
  int exit_code = -1;  // -2: timed out
  json result;         // null when none was written
  double wall_s = 0;
};

// Runs argv with stdout/stderr to log; stops it (SIGTERM, then SIGKILL) after timeout_s.
Run run(const std::vector<std::string>& argv, const std::string& log, const std::string& result_path,
        double timeout_s) {
  Run r;
  const auto start = Clock::now();
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) dup2(fileno(stdout), STDERR_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  bool stopped = false;
  while (true) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    if (!stopped && t > timeout_s) {
      kill(pid, SIGTERM);  // the launcher writes an aborted result and stops its children
      stopped = true;
    }
    if (stopped && t > timeout_s + 30) kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  r.exit_code = stopped ? -2 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(result_path);
  r.result = json::parse(in, nullptr, false);
  if (r.result.is_discarded()) r.result = nullptr;
  return r;
}

template <typename T>
bool number(const char* text, T* out) {
  const std::string s(text);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
}

int bad(const std::string& what) {
  std::fprintf(stderr, "error: chaos_soak: %s (see --help)\n", what.c_str());
  return 2;
}

const char* kHelp =
    "chaos_soak [--matches M] [--half S] [--seed S] [--kills N] [--camera blobs|image] [--domain-base D]\n"
    "           [--out DIR] [--bin-dir DIR] [--timeout-s S] [--json]\n"
    "Plays M matches with N random kills each (legged match --chaos) and each one's undisturbed twin;\n"
    "reports matches finished, processes killed, restarts, robot return times, and whether a match\n"
    "whose referee or world was killed kept its twin's truth_hash. Exit 1 if a match did not finish\n"
    "or such a kill changed truth_hash.\n"
    "  --matches 5  --half 30 (simulated s)  --seed 1  --kills 1  --camera blobs  --domain-base 190\n";

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--json") {
      o.json_out = true;
    } else if (a == "--matches" && has) {
      if (!number(argv[++i], &o.matches) || o.matches < 1 || o.matches > 1000) return bad("--matches: 1..1000");
    } else if (a == "--half" && has) {
      o.half_s = std::atof(argv[++i]);
      if (!(o.half_s > 0) || o.half_s > 600) return bad("--half: a number of seconds in (0, 600]");
    } else if (a == "--seed" && has) {
      if (!number(argv[++i], &o.seed)) return bad("--seed: a whole number");
    } else if (a == "--kills" && has) {
      if (!number(argv[++i], &o.kills) || o.kills < 1 || o.kills > 64) return bad("--kills: 1..64");
    } else if (a == "--camera" && has) {
      o.camera = argv[++i];
      if (o.camera != "blobs" && o.camera != "image") return bad("--camera: blobs or image");
    } else if (a == "--domain-base" && has) {
      if (!number(argv[++i], &o.domain_base) || o.domain_base < 0 || o.domain_base > 231) {
        return bad("--domain-base: 0..231");
      }
    } else if (a == "--out" && has) {
      o.out = argv[++i];
    } else if (a == "--bin-dir" && has) {
      o.bin_dir = argv[++i];
    } else if (a == "--timeout-s" && has) {
      o.timeout_s = std::atof(argv[++i]);
      if (!(o.timeout_s > 0)) return bad("--timeout-s: a positive number of seconds");
    } else {
      return bad("unknown argument '" + a + "'");
    }
  }
  if (o.out.empty()) o.out = "/tmp/legged-chaos-soak-" + std::to_string(getpid());
  if (o.timeout_s == 0) o.timeout_s = 60 + 20 * o.half_s;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return bad("--out: cannot create " + o.out + ": " + ec.message());
  const std::string legged = std::string(LEGGED_BIN_DIR) + "/legged";
  char half[32];
  std::snprintf(half, sizeof half, "%g", o.half_s);

  auto match_argv = [&](uint64_t seed, int domain, const std::string& result) {
    std::vector<std::string> v{legged, "match", "--half", half, "--seed", std::to_string(seed), "--camera", o.camera,
                               "--domain", std::to_string(domain), "--result", result, "--quiet"};
    if (!o.bin_dir.empty()) {
      v.push_back("--bin-dir");
      v.push_back(o.bin_dir);
    }
    return v;
  };

  json matches = json::array();
  int finished = 0, killed = 0, restarts = 0, compared = 0, equal = 0, unclean = 0, robot_losses = 0;
  std::vector<double> robot_away_s;
  bool ok = true;
  for (int i = 0; i < o.matches; ++i) {
    const uint64_t seed = o.seed + static_cast<uint64_t>(i);
    const std::string chaos = std::to_string(o.seed * 1000 + static_cast<uint64_t>(i)) + ":" + std::to_string(o.kills);
    const std::string tag = o.out + "/match-" + std::to_string(i);
    std::vector<std::string> match_args = match_argv(seed, o.domain_base, tag + ".json");
    match_args.push_back("--chaos");
    match_args.push_back(chaos);
    const Run c = run(match_args, tag + ".log", tag + ".json", o.timeout_s);
    const Run twin =
        run(match_argv(seed, o.domain_base + 1, tag + "-twin.json"), tag + "-twin.log", tag + "-twin.json", o.timeout_s);

    json m{{"match", i}, {"seed", seed}, {"chaos", chaos}, {"exit_code", c.exit_code}, {"wall_s", c.wall_s},
           {"twin_exit_code", twin.exit_code}, {"twin_wall_s", twin.wall_s}};
    const json& r = c.result;
    // Finished: the final whistle was blown (a launcher exit 1 after it, e.g.
    // a process that had to be stopped, is reported apart).
    const bool is_finished = r.is_object() && r.value("status", "") == "finished";
    if (is_finished && c.exit_code != 0) ++unclean;
    m["status"] = r.is_object() ? r.value("status", "?") : "no result";
    if (r.is_object() && r.contains("aborted_reason")) m["aborted_reason"] = r["aborted_reason"];
    finished += is_finished ? 1 : 0;
    ok = ok && is_finished;
    bool core_killed = false, robot_killed = false;
    json kills = json::array();
    if (r.is_object()) {
      for (const json& f : r.value("faults", json::array())) {
        if (f.value("kind", "") != "kill" || f["at_tick_seen"].is_null()) continue;
        const std::string p = f.value("process", "");
        kills.push_back({{"process", p}, {"tick", f["tick"]}, {"at_tick_seen", f["at_tick_seen"]}});
        ++killed;
        if (p == "worldsim" || p == "referee") {
          core_killed = true;
        } else {
          robot_killed = true;
        }
      }
      const json rs = r.value("restarts", json::array());
      restarts += static_cast<int>(rs.size());
      for (const json& x : rs) {
        if (x.contains("lost_command_id")) ++robot_losses;
        if (x.contains("returned_wall_s") && x["returned_wall_s"].is_number()) {
          robot_away_s.push_back(x["returned_wall_s"].get<double>() - x["wall_s"].get<double>());
        }
      }
      m["restarts"] = rs.size();
      m["score"] = r.value("score", json());
      m["truth_hash"] = r.value("truth_hash", json());
    }
    m["kills"] = kills;
    const bool twin_finished = twin.result.is_object() && twin.result.value("status", "") == "finished";
    m["twin_score"] = twin_finished ? twin.result.value("score", json()) : json();
    m["twin_truth_hash"] = twin_finished ? twin.result.value("truth_hash", json()) : json();
    // Only a match disturbed by nothing but referee/world kills must equal its twin.
    if (core_killed && !robot_killed) {
      ++compared;
      const bool same = is_finished && twin_finished && m["truth_hash"] == m["twin_truth_hash"];
      m["truth_equal"] = same;
      equal += same ? 1 : 0;
      ok = ok && same;
    } else {
      m["truth_equal"] = nullptr;
    }
    matches.push_back(m);
    if (!o.json_out) {
      const std::string status =
          m["status"].get<std::string>() + (c.exit_code != 0 ? " (launcher exit " + std::to_string(c.exit_code) + ")" : "");
      std::printf("match %d seed %llu chaos %s: %s, %zu kill(s) %s, %d restart(s)%s\n", i,
                  static_cast<unsigned long long>(seed), chaos.c_str(), status.c_str(),
                  kills.size(), kills.dump().c_str(), m.value("restarts", 0),
                  m["truth_equal"].is_null() ? ""
                  : m["truth_equal"].get<bool>() ? ", truth_hash equals the twin's"
                                                 : ", truth_hash DIFFERS from the twin's");
      std::fflush(stdout);
    }
  }
  double away_mean = 0, away_max = 0;
  for (double s : robot_away_s) {
    away_mean += s / robot_away_s.size();
    away_max = std::max(away_max, s);
  }
  const json summary{{"matches", o.matches},
                     {"finished", finished},
                     {"processes_killed", killed},
                     {"restarts", restarts},
                     {"core_kill_matches_compared", compared},
                     {"core_kill_truth_equal", equal},
                     {"finished_but_exit_nonzero", unclean},
                     {"robot_losses", robot_losses},
                     {"robot_returns", robot_away_s.size()},
                     {"robot_away_s_mean", away_mean},
                     {"robot_away_s_max", away_max},
                     {"half_s", o.half_s},
                     {"kills_per_match", o.kills},
                     {"out", o.out},
                     {"ok", ok}};
  if (o.json_out) {
    std::printf("%s\n", json{{"summary", summary}, {"matches", matches}}.dump(2).c_str());
  } else {
    std::printf(
        "chaos soak: %d/%d matches finished, %d processes killed, %d restarts; referee/world kills: %d/%d kept "
        "the twin's truth_hash; robots away %.2f s mean, %.2f s max (%zu of %d losses returned); %d finished "
        "with a launcher exit other than 0; results in %s\n",
        finished, o.matches, killed, restarts, equal, compared, away_mean, away_max, robot_away_s.size(),
        robot_losses, unclean, o.out.c_str());
  }
  return ok ? 0 : 1;
}
