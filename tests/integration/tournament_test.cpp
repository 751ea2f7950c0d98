// `legged tournament` end to end over DDS: a whole RoboCup 2000 tournament
// with 2 s halves, two matches at once, finishes with a champion, writes
// every file, and --resume on the finished output replays nothing. The
// tournament referee's TournamentState: a reader that joins late gets the
// state in force (transient local), and while matches play it names them
// with their live score and clock; --view serves the page of that state;
// an interrupted tournament stops everything and resumes where it stopped.
// Also its bad input. Wall time about three minutes on two cores.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "common/dds/security_settings.h"
#include "common/dds/topics.h"
#include "tests/integration/process_runner.h"
#include "tournamentPubSubTypes.h"

namespace legged::itest {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr const char* kProfile = "configs/dds/loopback.xml";

// A TournamentState reader joining the tournament's domain when created.
class StateReader {
 public:
  explicit StateReader(int domain) {
    // A viewer: under LEGGED_DDS_SECURE=1 it reads as the monitor identity.
    const Status secure = dds::configure_security(dds::SecureOptions{}, config_dir(), dds::SecurityIdentity::monitor());
    EXPECT_TRUE(secure.ok()) << secure.message();
    auto ctx = dds::DdsContext::create(domain, kProfile, "legged tournament test reader");
    EXPECT_TRUE(ctx.ok()) << ctx.status().message();
    if (!ctx.ok()) return;
    ctx_ = std::move(*ctx);
    const Status s = reader_.init(*ctx_, dds::kTournamentState.name, dds::kTournamentState.reader_profile);
    EXPECT_TRUE(s.ok()) << s.message();
  }
  // Every sample that arrives within `timeout`, in order.
  std::vector<msg::TournamentState> take_for(milliseconds timeout) {
    std::vector<msg::TournamentState> out;
    if (!ctx_) return out;
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
      reader_.wait(milliseconds(50));
      reader_.take_all([&](const msg::TournamentState& m) { out.push_back(m); });
    }
    return out;
  }
  // The first sample, waiting at most `timeout`.
  std::optional<msg::TournamentState> first(milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    std::optional<msg::TournamentState> got;
    while (ctx_ && !got && Clock::now() < until) {
      reader_.wait(milliseconds(50));
      reader_.take_all([&](const msg::TournamentState& m) {
        if (!got) got = m;
      });
    }
    return got;
  }

 private:
  std::unique_ptr<dds::DdsContext> ctx_;
  dds::TopicReader<msg::TournamentState, msg::TournamentStatePubSubType> reader_;
};

// GET http://127.0.0.1:port/path; the status line and body ("" when no
// answer).
std::string http_get(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string reply;
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string req = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (write(fd, req.data(), req.size()) == static_cast<ssize_t>(req.size())) {
      char buf[4096];
      for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) reply.append(buf, static_cast<size_t>(n));
    }
  }
  close(fd);
  return reply;
}

std::string http_body(const std::string& reply) {
  const size_t at = reply.find("\r\n\r\n");
  return at == std::string::npos ? "" : reply.substr(at + 4);
}

// Processes whose command line names `text` (e.g. a tournament's --out).
int processes_naming(const std::string& text) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    std::ifstream in(e.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find(text) != std::string::npos) ++n;
  }
  return n;
}

size_t count_of(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

const msg::TournamentMatch* match_of(const msg::TournamentState& m, const std::string& id) {
  for (const auto& x : m.matches()) {
    if (x.id() == id) return &x;
  }
  return nullptr;
}

TEST(Tournament, ShortTournamentFinishesWritesItsFilesAndResumesWithoutReplaying) {
  const std::string out = fresh_dir("tournament") + "/out";
  const std::vector<std::string> argv = {"legged",        "tournament",
                                         "--half",        "2",
                                         "--jobs",        "2",
                                         "--out",         out,
                                         "--domain-base", std::to_string(test_domain(0))};
  const RunResult r = run_binary(argv, seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("champion: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("third place: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("### Pool A"), std::string::npos) << r.out;
  // Not a terminal: one plain line per played match (19: Essex v UNSW is a forfeit).
  size_t lines = 0;
  for (size_t at = r.err.find("tournament: ["); at != std::string::npos; at = r.err.find("tournament: [", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 19u) << r.err;

  for (const char* f : {"state.json", "pools.md", "pools.json", "bracket.md", "bracket.json", "report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const nlohmann::json state = read_json(out + "/state.json");
  ASSERT_FALSE(state.is_discarded());
  EXPECT_EQ(state["results"].size(), 20u);
  const nlohmann::json bracket = read_json(out + "/bracket.json");
  ASSERT_FALSE(bracket.is_discarded());
  ASSERT_TRUE(bracket.contains("placings")) << bracket.dump();
  const nlohmann::json forfeit = read_json(out + "/matches/pool-C-1.json");
  EXPECT_EQ(forfeit.value("status", ""), "forfeit") << forfeit.dump();
  const nlohmann::json final_match = read_json(out + "/matches/final.json");
  ASSERT_FALSE(final_match.is_discarded());
  EXPECT_EQ(final_match.value("status", ""), "finished");
  EXPECT_EQ(final_match.value("match_id", ""), "final");
  if (final_match["score"][0] == final_match["score"][1]) {
    EXPECT_TRUE(final_match.contains("shootout")) << final_match.dump();
  }

  const auto final_written = std::filesystem::last_write_time(out + "/matches/final.json");
  const RunResult again = run_binary({"legged", "tournament", "--half", "2", "--jobs", "2", "--out", out, "--resume",
                                      "--domain-base", std::to_string(test_domain(0))},
                                     seconds(60));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("19/19 matches already played"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("tournament: ["), std::string::npos) << "a match was replayed: " << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(out + "/matches/final.json"), final_written);
  const size_t champion_at = r.out.find("champion: ");
  EXPECT_EQ(again.out.substr(again.out.find("champion: "), 40), r.out.substr(champion_at, 40));
}

// The referee alone (no launcher, so no world ever comes): it schedules the
// first two matches and then waits for their worlds, publishing nothing
// more. A reader that joins seconds later must still get that state, from
// the writer's history.
TEST(Tournament, AReaderThatJoinsLateGetsTheStateInForceFromTheWritersHistory) {
  const std::string out = fresh_dir("tournament_late") + "/out";
  const int base = test_domain(3);
  const int domain = test_domain(5);
  const pid_t referee = start_binary({"referee", "--tournament", "configs/tournaments/robocup2000.yaml", "--half", "2",
                                      "--jobs", "2", "--domain", std::to_string(domain), "--domain-base",
                                      std::to_string(base), "--out", out},
                                     fresh_dir("tournament_late_log") + "/referee.log");
  std::this_thread::sleep_for(seconds(4));
  StateReader late(domain);
  const std::optional<msg::TournamentState> got = late.first(milliseconds(5000));
  // Nothing changes while the matches wait for their worlds: no further
  // revision comes, so the one received was the stored one.
  const std::vector<msg::TournamentState> more = late.take_for(milliseconds(2000));
  kill(referee, SIGTERM);
  EXPECT_EQ(wait_pid(referee, seconds(30)), 1) << "an interrupted tournament exits 1";
  ASSERT_TRUE(got) << "a late reader got no TournamentState";
  EXPECT_TRUE(more.empty()) << more.size() << " more revisions while nothing changed";
  EXPECT_GE(got->revision(), 2u);
  EXPECT_FALSE(got->finished());
  int scheduled = 0;
  for (const auto& m : got->matches()) {
    if (m.status() != msg::MATCH_STATUS_SCHEDULED) continue;
    ++scheduled;
    EXPECT_TRUE(m.domain() == base || m.domain() == base + 1) << m.id() << " on domain " << m.domain();
    EXPECT_EQ(m.attempt(), 1) << m.id();
    EXPECT_FALSE(m.home_team().to_string().empty()) << m.id();
  }
  EXPECT_EQ(scheduled, 2);
  const msg::TournamentMatch* a1 = match_of(*got, "pool-A-1");
  ASSERT_NE(a1, nullptr);
  EXPECT_EQ(a1->status(), msg::MATCH_STATUS_SCHEDULED);
  const msg::TournamentMatch* forfeit = match_of(*got, "pool-C-1");
  ASSERT_NE(forfeit, nullptr);
  EXPECT_EQ(forfeit->status(), msg::MATCH_STATUS_FORFEIT);
  const msg::TournamentMatch* final_match = match_of(*got, "final");
  ASSERT_NE(final_match, nullptr);
  EXPECT_EQ(final_match->status(), msg::MATCH_STATUS_WAITING);
  EXPECT_EQ(final_match->domain(), -1);
}

// While `legged tournament` plays, a reader that joins late sees the
// matches being played with their live score and clock; the score it saw
// live never exceeds the match's result, and a finished match's state
// names its result file and its final score.
TEST(Tournament, TheStateNamesTheMatchesBeingPlayedWithTheirLiveScore) {
  const std::string out = fresh_dir("tournament_live") + "/out";
  const int base = test_domain(6);
  const pid_t launcher = start_binary({"legged", "tournament", "--half", "20", "--jobs", "2", "--out", out,
                                       "--domain-base", std::to_string(base)},
                                      fresh_dir("tournament_live_log") + "/tournament.log");
  std::this_thread::sleep_for(seconds(5));
  StateReader late(base + 2);  // the tournament's domain: domain-base + jobs
  struct Seen {
    int64_t first_tick = -1, last_tick = -1;
    int home = 0, away = 0;  // the highest live score seen
    int domain = -1;
    std::optional<msg::TournamentMatch> finished;
  };
  std::map<std::string, Seen> seen;
  const auto until = Clock::now() + seconds(120);
  auto finished_after_playing = [&] {
    int n = 0;
    for (const auto& [id, s] : seen) n += s.finished && s.first_tick >= 0 ? 1 : 0;
    return n;
  };
  while (Clock::now() < until && finished_after_playing() < 2) {
    for (const msg::TournamentState& st : late.take_for(milliseconds(200))) {
      for (const auto& m : st.matches()) {
        Seen& s = seen[m.id().to_string()];
        if (m.status() == msg::MATCH_STATUS_PLAYING && m.tick() >= 0) {
          if (s.first_tick < 0) s.first_tick = m.tick();
          EXPECT_GE(m.tick(), s.last_tick) << m.id() << ": the live clock went back";
          s.last_tick = m.tick();
          s.home = std::max<int>(s.home, m.home_goals());
          s.away = std::max<int>(s.away, m.away_goals());
          s.domain = m.domain();
          EXPECT_TRUE(m.half() == 1 || m.half() == 2) << m.id();
          EXPECT_GE(m.half_remaining_s(), 0.0) << m.id();
          EXPECT_LE(m.half_remaining_s(), 20.0) << m.id();
        }
        if (m.status() == msg::MATCH_STATUS_FINISHED && !s.finished) s.finished = m;
      }
    }
  }
  kill(launcher, SIGTERM);
  EXPECT_EQ(wait_pid(launcher, seconds(60)), 1) << "an interrupted tournament exits 1";
  ASSERT_GE(finished_after_playing(), 2) << "no two matches were seen playing and then finished";
  for (const auto& [id, s] : seen) {
    if (!s.finished || s.first_tick < 0) continue;
    EXPECT_GT(s.last_tick, s.first_tick) << id << ": its live clock never moved";
    EXPECT_TRUE(s.domain == base || s.domain == base + 1) << id << " played on domain " << s.domain;
    const nlohmann::json result = read_json(s.finished->result_path().to_string());
    ASSERT_FALSE(result.is_discarded()) << id << ": " << s.finished->result_path().to_string();
    EXPECT_EQ(result.value("match_id", ""), id);
    EXPECT_EQ(result["score"][0].get<int>(), s.finished->home_goals()) << id;
    EXPECT_EQ(result["score"][1].get<int>(), s.finished->away_goals()) << id;
    EXPECT_LE(s.home, s.finished->home_goals()) << id << ": a live score above the result";
    EXPECT_LE(s.away, s.finished->away_goals()) << id << ": a live score above the result";
    EXPECT_EQ(result["ticks"].get<int64_t>(), s.finished->tick() + 1) << id << ": the last tick decided";
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/state.json"));
}

// --view: the page and the state it reads, while the first matches play:
// the tables and the matches in play with their live score, and a replay
// refused for a match not yet played.
TEST(Tournament, ViewServesThePageWithTheStateOfTheMatchesBeingPlayed) {
  const std::string out = fresh_dir("tournament_view") + "/out";
  const int base = test_domain(6);
  const int port = 20000 + 10 * test_domain(9);
  const pid_t launcher = start_binary({"legged", "tournament", "--half", "20", "--jobs", "2", "--out", out,
                                       "--domain-base", std::to_string(base), "--view", "--view-port",
                                       std::to_string(port)},
                                      fresh_dir("tournament_view_log") + "/tournament.log");
  nlohmann::json state;
  bool playing = false;
  const auto until = Clock::now() + seconds(60);
  while (Clock::now() < until && !playing) {
    std::this_thread::sleep_for(milliseconds(300));
    state = nlohmann::json::parse(http_body(http_get(port, "/api/tournament")), nullptr, false);
    if (state.is_discarded() || !state.contains("matches")) continue;
    for (const auto& m : state["matches"]) playing = playing || m.value("status", "") == "playing";
  }
  const std::string page = http_get(port, "/tournament");
  const std::string replay = http_get(port, "/api/replay?match=final");
  kill(launcher, SIGTERM);
  EXPECT_EQ(wait_pid(launcher, seconds(60)), 1) << "an interrupted tournament exits 1";
  ASSERT_TRUE(playing) << "the page's state never showed a match being played: " << state.dump();
  EXPECT_NE(page.find("200 OK"), std::string::npos) << page.substr(0, 200);
  EXPECT_NE(page.find("tournament.js"), std::string::npos) << page.substr(0, 400);
  EXPECT_EQ(state["pools"].size(), 4u);
  EXPECT_EQ(state["matches"].size(), 20u);
  for (const auto& m : state["matches"]) {
    if (m["status"] != "playing") continue;
    EXPECT_TRUE(m["domain"] == base || m["domain"] == base + 1) << m.dump();
    EXPECT_GE(m["tick"].get<int>(), 0) << m.dump();
    EXPECT_FALSE(m["home"].get<std::string>().empty()) << m.dump();
    EXPECT_TRUE(m.contains("home_goals") && m.contains("half_remaining_s")) << m.dump();
  }
  EXPECT_NE(replay.find("404"), std::string::npos) << replay;
  EXPECT_NE(replay.find("is not finished"), std::string::npos) << replay;
}

// Ctrl-C mid-tournament: the launcher stops the referee and every match's
// processes and exits 1 with the state saved; --resume plays exactly the
// matches without a result and finishes.
TEST(Tournament, AnInterruptedTournamentStopsEverythingAndResumesWhereItStopped) {
  const std::string out = fresh_dir("tournament_interrupted") + "/out";
  const std::string log = fresh_dir("tournament_interrupted_log") + "/tournament.log";
  const std::vector<std::string> argv = {"legged", "tournament", "--half", "2", "--jobs", "2", "--out", out,
                                         "--domain-base", std::to_string(test_domain(3))};
  const pid_t launcher = start_binary(argv, log);
  std::this_thread::sleep_for(seconds(15));
  kill(launcher, SIGINT);
  const auto interrupted_at = Clock::now();
  EXPECT_EQ(wait_pid(launcher, seconds(60)), 1);
  EXPECT_LT(Clock::now() - interrupted_at, seconds(15)) << "the interrupt took long";
  EXPECT_EQ(processes_naming(out), 0) << "a process of the interrupted tournament still runs";
  std::ifstream in(log + ".err");  // start_binary's stderr
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("error: tournament: interrupted"), std::string::npos) << err;
  const nlohmann::json state = read_json(out + "/state.json");
  ASSERT_FALSE(state.is_discarded());
  const size_t played = state["results"].size() - 1;  // Essex v UNSW is a forfeit
  ASSERT_GT(played, 0u) << "nothing was played in 15 s";
  ASSERT_LT(played, 19u) << "the tournament finished before the interrupt";

  std::vector<std::string> resume = argv;
  resume.push_back("--resume");
  const RunResult again = run_binary(resume, seconds(300));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find(std::to_string(played) + "/19 matches already played"), std::string::npos) << again.err;
  EXPECT_EQ(count_of(again.err, "tournament: ["), 19 - played) << again.err;
  EXPECT_NE(again.out.find("champion: "), std::string::npos) << again.out;
  EXPECT_EQ(read_json(out + "/state.json")["results"].size(), 20u);
}

TEST(Tournament, BadInputIsRefusedBeforeAnythingIsPlayed) {
  expect_bad_input(run_binary({"legged", "tournament", "no/such/tournament.yaml"}, seconds(30)),
                   "error: tournament: no/such/tournament.yaml: no such file");
  expect_bad_input(run_binary({"legged", "tournament", "--jobs", "0"}, seconds(30)), "error: --jobs: ");
  expect_bad_input(run_binary({"legged", "tournament", "--half", "0"}, seconds(30)), "error: --half: ");
  expect_bad_input(run_binary({"legged", "tournament", "--half", "-1"}, seconds(30)), "error: --half: ");
  // The tournament referee's own.
  expect_bad_input(run_binary({"referee", "--tournament", "no/such/tournament.yaml"}, seconds(30)),
                   "error: --tournament: no/such/tournament.yaml: no such file");
  expect_bad_input(run_binary({"referee", "--jobs", "2"}, seconds(30)), "error: --jobs: needs --tournament FILE");
  expect_bad_input(run_binary({"referee", "--tournament", "configs/tournaments/robocup2000.yaml", "--journal", "j"},
                              seconds(30)),
                   "error: --tournament: --journal is for a single match");
  expect_bad_input(run_binary({"referee", "--tournament", "configs/tournaments/robocup2000.yaml", "--jobs", "0"},
                              seconds(30)),
                   "error: --jobs: ");
  expect_bad_input(run_binary({"referee", "--tournament", "configs/tournaments/robocup2000.yaml", "--domain", "7",
                               "--domain-base", "6", "--jobs", "2"},
                              seconds(30)),
                   "error: --domain: 7 is one of the match domains 6..7");
}

}  // namespace
}  // namespace legged::itest
