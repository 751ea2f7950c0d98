// Team messages over DDS with the real processes (docs/teamcomm.md):
// - bad TeamMessages injected into a running match (another team's robot on
//   our topic, NaN pose, robot id > 5, team mismatch, unknown team) are
//   ignored with one rate-limited log line per cause, and the robots keep
//   playing until the match completes;
// - with --teamcomm off no robot publishes or subscribes the team topics,
//   and the match still plays;
// - the same seed gives every robot the same team reports, report for
//   report (the delivery digest), and the same match.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "common/dds/dds_context.h"
#include "common/dds/security_settings.h"
#include "common/dds/topics.h"
#include "teamPubSubTypes.h"
#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

constexpr const char* kProfile = "configs/dds/loopback.xml";
const std::vector<std::string> kRobots = {"red-1", "red-2", "red-3", "blue-1", "blue-2", "blue-3"};

using TeamWriter = dds::TopicWriter<msg::TeamMessage, msg::TeamMessagePubSubType>;
using TeamReader = dds::TopicReader<msg::TeamMessage, msg::TeamMessagePubSubType>;

std::vector<std::string> match_args(const std::string& dir, const std::string& name, int domain_slot, int seed) {
  return {"legged", "match", "--half", "10", "--seed", std::to_string(seed), "--camera", "blobs", "--domain",
          std::to_string(test_domain(domain_slot)), "--result", dir + "/" + name + ".json", "--quiet"};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

nlohmann::json robot_timing(const std::string& dir, const std::string& name, const std::string& robot) {
  return read_json(dir + "/" + name + ".logs/robot-" + robot + ".timing.json");
}

// The match finished, every process ended cleanly, and every robot kept
// playing: it answered every tick and ran a cycle for all but the last one
// (a robot stops at the final whistle and may leave the very last frame
// unrun: the world no longer needs it).
void expect_played_through(const std::string& dir, const std::string& name) {
  const nlohmann::json res = read_json(dir + "/" + name + ".json");
  ASSERT_FALSE(res.is_discarded());
  EXPECT_EQ(res["status"], "finished");
  for (const auto& m : res["missed_answers"]) EXPECT_EQ(m.get<int>(), 0);
  for (const auto& p : res["processes"]) EXPECT_EQ(p["exit_code"], 0) << p["name"];
  for (const std::string& robot : kRobots) {
    const nlohmann::json t = robot_timing(dir, name, robot);
    ASSERT_FALSE(t.is_discarded()) << robot;
    EXPECT_GE(t["cycles"].get<int>(), res["ticks"].get<int>() - 1) << robot;
  }
}

msg::TeamMessage sample(uint16_t robot_id, uint8_t team, int32_t tick) {
  msg::TeamMessage m;
  m.robot_id(robot_id);
  m.team(team);
  m.tick(tick);
  m.pose_confidence(500);
  return m;
}

// What the injector writes on the red topic, and the cause each robot logs.
// The ticks are negative where the id is a real teammate's, so the spoof
// cannot stand in for that teammate's due report. A robot drops samples
// with its own id unseen (DDS hands a participant its own samples back), so
// the robot whose id a sample carries does not log it.
struct BadSample {
  msg::TeamMessage m;
  std::string cause;
};

std::vector<BadSample> bad_red_samples() {
  std::vector<BadSample> bad;
  bad.push_back({sample(3, 1, 40), "from the other team"});  // blue-1, on the red topic
  msg::TeamMessage nan_pose = sample(1, 0, -7);
  nan_pose.pose().x_m(std::numeric_limits<double>::quiet_NaN());
  bad.push_back({nan_pose, "a field is NaN or infinite"});
  bad.push_back({sample(9, 0, 40), "robot id out of range"});
  bad.push_back({sample(2, 1, -7), "team mismatch"});   // red-3's id, blue's team
  bad.push_back({sample(1, 7, -7), "unknown team"});
  return bad;
}

TEST(Teamcomm, BadMessagesInARunningMatchAreIgnoredWithOneLinePerCauseAndTheMatchCompletes) {
  const std::string dir = fresh_dir("teamcomm_bad");
  const int slot = 5;
  auto ctx = dds::DdsContext::create(test_domain(slot), kProfile, "legged teamcomm injector");
  ASSERT_TRUE(ctx.ok()) << ctx.status().message();
  TeamWriter red;
  ASSERT_TRUE(red.init(**ctx, dds::team_message_topic(TeamColour::kRed), dds::kTeamMessageWriterProfile).ok());

  const pid_t match = start_binary(match_args(dir, "bad", slot, 31), dir + "/bad.out");
  ASSERT_GT(match, 0);
  std::atomic<bool> stop{false};
  std::atomic<int> written{0}, most_matched{0};
  std::thread injector([&] {
    const std::vector<BadSample> bad = bad_red_samples();
    while (!stop) {
      for (const BadSample& b : bad) red.write(b.m);
      written += static_cast<int>(bad.size());
      most_matched = std::max(most_matched.load(), red.matched());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const int code = wait_pid(match, std::chrono::seconds(240));
  stop = true;
  injector.join();
  ASSERT_EQ(code, 0) << read_text(dir + "/bad.out");
  expect_played_through(dir, "bad");
  if (dds::secure_from_env()) {
    // A secure match (LEGGED_DDS_SECURE=1): this injector has no
    // certificate, so no robot matches it and nothing of it is refused,
    // because nothing of it arrives (docs/security.md).
    EXPECT_EQ(most_matched.load(), 0) << "an unauthenticated writer reached a secure robot";
    for (uint16_t wire = 0; wire < 3; ++wire) {
      const nlohmann::json comm = robot_timing(dir, "bad", kRobots[wire])["teamcomm"];
      ASSERT_TRUE(comm.is_object()) << kRobots[wire];
      for (const BadSample& b : bad_red_samples()) EXPECT_EQ(comm["refused"].value(b.cause, 0), 0) << b.cause;
      EXPECT_GT(comm["accepted"].get<int>(), 0) << kRobots[wire];
    }
    return;
  }
  EXPECT_EQ(most_matched.load(), 3) << "the three red robots read the red topic";

  for (uint16_t wire = 0; wire < 3; ++wire) {
    const std::string robot = kRobots[wire];
    const std::string log = read_text(dir + "/bad.logs/robot-" + robot + ".log");
    const nlohmann::json comm = robot_timing(dir, "bad", robot)["teamcomm"];
    ASSERT_TRUE(comm.is_object()) << robot;
    for (const BadSample& b : bad_red_samples()) {
      if (b.m.robot_id() == wire) continue;
      const int refused = comm["refused"].value(b.cause, 0);
      const int lines = count_of(log, ": " + b.cause + " (");
      // Many refused, few lines: the 1st, 10th, 100th ... of each cause.
      EXPECT_GT(refused, 20) << robot << ": " << b.cause;
      EXPECT_GE(lines, 1) << robot << ": " << b.cause << "\n" << log;
      EXPECT_LE(lines, 1 + static_cast<int>(std::log10(std::max(refused, 1)))) << robot << ": " << b.cause;
    }
    // The real teammates' reports still got through.
    EXPECT_GT(comm["accepted"].get<int>(), 0) << robot;
    EXPECT_GT(comm["delivered_reports"].get<int>(), 0) << robot;
  }
}

TEST(Teamcomm, WithTeamcommOffNoRobotTouchesTheTeamTopicsAndTheMatchPlays) {
  const std::string dir = fresh_dir("teamcomm_off");
  const int slot = 6;
  auto ctx = dds::DdsContext::create(test_domain(slot), kProfile, "legged teamcomm watcher");
  ASSERT_TRUE(ctx.ok()) << ctx.status().message();
  std::map<TeamColour, TeamWriter> writers;
  std::map<TeamColour, TeamReader> readers;
  for (TeamColour team : {TeamColour::kRed, TeamColour::kBlue}) {
    const std::string topic = dds::team_message_topic(team);
    ASSERT_TRUE(writers[team].init(**ctx, topic, dds::kTeamMessageWriterProfile).ok());
    ASSERT_TRUE(readers[team].init(**ctx, topic, dds::kTeamMessageReaderProfile).ok());
  }
  std::vector<std::string> args = match_args(dir, "off", slot, 31);
  args.insert(args.end(), {"--teamcomm", "off"});
  const pid_t match = start_binary(args, dir + "/off.out");
  ASSERT_GT(match, 0);
  std::atomic<bool> stop{false};
  std::atomic<int> most_matched{0}, samples{0};
  std::thread watcher([&] {
    while (!stop) {
      for (auto& [team, w] : writers) most_matched = std::max(most_matched.load(), w.matched() - 1);  // minus ours
      for (auto& [team, r] : readers) {
        // Our own writer never writes, so any sample is a robot's.
        samples += r.take_all([](const msg::TeamMessage&) {});
        most_matched = std::max(most_matched.load(), r.matched() - 1);  // minus ours
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  const int code = wait_pid(match, std::chrono::seconds(240));
  stop = true;
  watcher.join();
  ASSERT_EQ(code, 0) << read_text(dir + "/off.out");
  expect_played_through(dir, "off");
  EXPECT_EQ(most_matched.load(), 0) << "a robot publishes or subscribes a team topic with --teamcomm off";
  EXPECT_EQ(samples.load(), 0);
  for (const std::string& robot : kRobots) {
    EXPECT_FALSE(robot_timing(dir, "off", robot).contains("teamcomm")) << robot;
  }
}

TEST(Teamcomm, TheSameSeedDeliversEveryRobotTheSameReports) {
  const std::string dir = fresh_dir("teamcomm_same");
  for (auto [name, slot] : {std::pair{"a", 7}, std::pair{"b", 8}}) {
    const RunResult r = run_binary(match_args(dir, name, slot, 31), std::chrono::seconds(240));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    expect_played_through(dir, name);
  }
  EXPECT_EQ(read_json(dir + "/a.json")["truth_hash"], read_json(dir + "/b.json")["truth_hash"]);
  for (const std::string& robot : kRobots) {
    const nlohmann::json a = robot_timing(dir, "a", robot)["teamcomm"];
    const nlohmann::json b = robot_timing(dir, "b", robot)["teamcomm"];
    ASSERT_TRUE(a.is_object() && b.is_object()) << robot;
    // Two teammates, a report each every 5 ticks: hundreds of deliveries.
    EXPECT_GT(a["delivered_reports"].get<int>(), 500) << robot;
    // Report for report the same through every checkpoint (each 100 ticks)
    // of the 651-tick match.
    const nlohmann::json& ca = a["delivery_checkpoints"];
    const nlohmann::json& cb = b["delivery_checkpoints"];
    ASSERT_GE(ca.size(), 6u) << robot;
    EXPECT_EQ(ca, cb) << robot;
    EXPECT_EQ(a["gave_up"], 0) << robot;
    EXPECT_EQ(b["gave_up"], 0) << robot;
  }
}

}  // namespace
}  // namespace legged::itest
