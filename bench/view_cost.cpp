// The match view's cost to a match: full blob-camera matches over DDS
// played side by side in one run, without a view and with `--view` and a
// page connected, alternating (plain, viewed, viewed, plain, ...) so that
// a drift in the machine's load falls on both; reports each run's ticks per
// second and the viewed runs' loss against the plain ones (target: at most
// 5 %; the tool exits 1 when it is missed, --no-targets: report only).
//
//   build/bin/view_cost [--half 600] [--seed 1] [--pairs 1] [--page browser|socket]
//                       [--shows field|all] [--browser-nice] [--json]
//
// --page browser (default): Debian's chromium, headless, on the page,
// drawing on the same cores as the match; --page socket: a WebSocket
// client that reads every byte without drawing (the view's own cost: its
// DDS readers, frames and camera views). --shows field (default): the page
// as it opens (the field, the score, the events); all: the beliefs too and
// robot 0's camera (the view then also reads RobotStatus and one robot's
// SensorFrames). --browser-nice runs chromium at nice 19, as a person
// watching on the machine that plays the match can.
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "launch/eval/target_sheet.h"

namespace {

constexpr double kTargetLostFraction = 0.05;  // of the plain runs' ticks per second

pid_t spawn(const std::vector<std::string>& args, int stderr_fd) {
  std::vector<char*> cargs;
  for (const auto& s : args) cargs.push_back(const_cast<char*>(s.c_str()));
  cargs.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (stderr_fd >= 0) dup2(stderr_fd, STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    if (stderr_fd < 0) dup2(null, STDERR_FILENO);
    execvp(cargs[0], cargs.data());
    _exit(127);
  }
  return pid;
}

// Reads lines from `fd` until one has the view's URL; returns its port (0: none).
int read_view_port(int fd, std::string* url) {
  std::string text;
  char buf[512];
  const std::string said = "watch it at ", host = "http://127.0.0.1:";
  while (true) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) return 0;
    text.append(buf, static_cast<size_t>(n));
    const size_t at = text.find(said + host);
    if (at == std::string::npos) continue;
    const size_t digits = at + said.size() + host.size();
    size_t end = digits;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    if (end == text.size()) continue;  // the rest of the URL is still to come
    if (end == digits || text[end] != '/') return 0;
    const std::string port = text.substr(digits, end - digits);
    *url = host + port + "/";
    return std::stoi(port);
  }
}

// A page without drawing: upgrade, ask for the beliefs and robot 0's camera, read everything.
void socket_page(int port, bool all, std::atomic<bool>* stop, std::atomic<long long>* bytes) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return;
  }
  const std::string req =
      "GET /ws/match HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  (void)!write(fd, req.data(), req.size());
  const std::vector<std::string> asks = all ? std::vector<std::string>{"{\"beliefs\":true}", "{\"camera\":0}"}
                                            : std::vector<std::string>{"{\"beliefs\":false}"};
  for (const std::string& payload : asks) {
    std::string frame = {static_cast<char>(0x81), static_cast<char>(0x80 | payload.size()), 1, 2, 3, 4};
    for (size_t i = 0; i < payload.size(); ++i) frame.push_back(static_cast<char>(payload[i] ^ (1 + i % 4)));
    (void)!write(fd, frame.data(), frame.size());
  }
  timeval tv{0, 200000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char buf[65536];
  while (!*stop) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n > 0) *bytes += n;
  }
  close(fd);
}

struct Run {
  bool viewed = false;
  double ticks = 0, wall_s = 0;
  long long page_bytes = 0;
};

bool play(const std::string& half, const std::string& seed, bool viewed, const std::string& page, bool all,
          bool browser_nice, Run* out) {
  const std::string result = "/tmp/legged-view-cost-" + std::to_string(getpid()) + ".json";
  std::vector<std::string> args = {std::string(LEGGED_BIN_DIR) + "/legged", "match", "--half", half, "--seed", seed,
                                   "--camera", "blobs", "--quiet", "--result", result};
  int pipe_fd[2] = {-1, -1};
  if (viewed) {
    for (const char* a : {"--view", "--view-port", "0"}) args.push_back(a);
    if (pipe(pipe_fd) != 0) return false;
  }
  const pid_t match = spawn(args, viewed ? pipe_fd[1] : -1);
  pid_t browser = -1;
  std::atomic<bool> stop{false};
  std::atomic<long long> bytes{0};
  std::thread reader;
  std::thread drain;
  if (viewed) {
    close(pipe_fd[1]);
    std::string url;
    const int port = read_view_port(pipe_fd[0], &url);
    drain = std::thread([fd = pipe_fd[0]] {
      char b[512];
      while (read(fd, b, sizeof b) > 0) {
      }
      close(fd);
    });
    if (port == 0) {
      std::fprintf(stderr, "error: view_cost: the viewed match printed no URL\n");
    } else if (page == "browser") {
      const std::string profile = "/tmp/legged-view-cost-chromium-" + std::to_string(getpid());
      std::vector<std::string> cmd;
      if (browser_nice) cmd = {"nice", "-n", "19"};
      for (const std::string& a : std::vector<std::string>{"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                       "--disable-background-networking", "--disable-component-update", "--no-pings",
                       "--disable-features=MediaRouter,DialMediaRouteProvider,OptimizationHints,Translate",
                       "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1", "--window-size=1280,820",
                       "--user-data-dir=" + profile, url + (all ? "?beliefs=1&camera=0" : "")}) {
        cmd.push_back(a);
      }
      browser = spawn(cmd, -1);
    } else {
      reader = std::thread(socket_page, port, all, &stop, &bytes);
    }
  }
  int status = 0;
  waitpid(match, &status, 0);
  stop = true;
  if (reader.joinable()) reader.join();
  if (browser > 0) {
    kill(browser, SIGTERM);
    waitpid(browser, nullptr, 0);
  }
  if (drain.joinable()) drain.join();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "error: view_cost: a match failed (exit %d)\n", WEXITSTATUS(status));
    return false;
  }
  std::ifstream in(result);
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  std::remove(result.c_str());
  if (r.is_discarded()) return false;
  out->viewed = viewed;
  out->ticks = r["ticks"].get<double>();
  out->wall_s = r["wall_s"].get<double>();
  out->page_bytes = bytes;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string half = "600", seed = "1", page = "browser", shows = "field";
  int pairs = 1;
  bool browser_nice = false;
  legged::launch::ReportOptions report_options;
  CLI::App app{
      "full blob-camera matches over DDS without and with --view and a page connected, alternating; reports\n"
      "the loss of ticks per second and exits 1 when it is above the target of 5 %",
      "view_cost"};
  app.add_option("--half", half, "seconds per half")->capture_default_str();
  app.add_option("--seed", seed, "match seed")->capture_default_str();
  app.add_option("--pairs", pairs, "pairs of matches (plain and viewed)")->check(CLI::Range(1, 20))->capture_default_str();
  app.add_option("--page", page, "browser (headless chromium drawing it) or socket (a client reading every byte)")
      ->check(CLI::IsMember({"browser", "socket"}))
      ->capture_default_str();
  app.add_option("--shows", shows, "field (the page as it opens) or all (beliefs and robot 0's camera too)")
      ->check(CLI::IsMember({"field", "all"}))
      ->capture_default_str();
  app.add_flag("--browser-nice", browser_nice, "run chromium at nice 19");
  legged::launch::add_report_options(app, &report_options);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  std::vector<Run> runs;
  for (int p = 0; p < pairs; ++p) {
    for (int k = 0; k < 2; ++k) {
      const bool viewed = (p % 2 == 0) ? k == 1 : k == 0;
      Run r;
      if (!play(half, seed, viewed, page, shows == "all", browser_nice, &r)) return 1;
      std::printf("%s: %.0f ticks in %.1f s = %.0f ticks/s%s\n", viewed ? "viewed" : "plain ", r.ticks, r.wall_s,
                  r.ticks / r.wall_s,
                  viewed && page == "socket" ? (" (page read " + std::to_string(r.page_bytes) + " bytes)").c_str() : "");
      std::fflush(stdout);
      runs.push_back(r);
    }
  }
  double plain_ticks = 0, plain_wall = 0, viewed_ticks = 0, viewed_wall = 0;
  nlohmann::json list = nlohmann::json::array();
  for (const Run& r : runs) {
    (r.viewed ? viewed_ticks : plain_ticks) += r.ticks;
    (r.viewed ? viewed_wall : plain_wall) += r.wall_s;
    list.push_back({{"viewed", r.viewed}, {"ticks", r.ticks}, {"wall_s", r.wall_s}, {"ticks_per_s", r.ticks / r.wall_s}});
  }
  const double plain_rate = plain_ticks / plain_wall, viewed_rate = viewed_ticks / viewed_wall;
  const double loss_pct = 100.0 * (1.0 - viewed_rate / plain_rate);
  std::printf("view cost (%s page showing %s): plain %.0f ticks/s, viewed %.0f ticks/s: %.1f %% lost\n", page.c_str(),
              shows.c_str(), plain_rate, viewed_rate, loss_pct);
  legged::launch::TargetSheet targets;
  targets.add({"ticks_per_s_lost", loss_pct / 100.0, legged::launch::TargetBound::kAtMost, kTargetLostFraction, 0.0,
               legged::launch::TargetUnit::kFraction, ""});
  targets.print(stdout);
  nlohmann::json summary{{"page", page},
                         {"shows", shows},
                         {"browser_nice", browser_nice},
                         {"half_s", half},
                         {"seed", seed},
                         {"runs", list},
                         {"plain_ticks_per_s", plain_rate},
                         {"viewed_ticks_per_s", viewed_rate},
                         {"loss_pct", loss_pct}};
  return legged::launch::finish_report(targets, std::move(summary), report_options);
}
