#include "robot/app/robot_node.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <cstdio>
#include <fstream>
#include <thread>

#include "actuatorPubSubTypes.h"
#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/shutdown.h"
#include "common/dds/topics.h"
#include "common/field/field_model.h"
#include "gamePubSubTypes.h"
#include "robot/app/robot_msg.h"
#include "robot/app/robot_tick.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/figure/frame_dumper.h"
#include "robot/perception/robots/robot_distance_file.h"
#include "robot/vision/default_colour_table.h"
#include "sensorPubSubTypes.h"
#include "statusPubSubTypes.h"
#include "teamcomm/dds/team_channel.h"

namespace legged::robot {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

constexpr const char* kNamePrefix = "legged robot ";

// "legged robot red-2 #<incarnation> @<start ns>": the start stamp decides
// which of two robots with the same identity and incarnation was there
// first. Wall time is used only for this, never in a decision of the game.
std::string participant_name(RobotId id, int incarnation, int64_t start_ns) {
  return kNamePrefix + id.name() + " #" + std::to_string(incarnation) + " @" + std::to_string(start_ns);
}

// True when another participant claims the same robot with a later
// incarnation, or with the same one and an earlier start. An earlier
// incarnation is a predecessor the launcher has seen die.
bool duplicate_running(const dds::DdsContext& ctx, RobotId id, int incarnation, int64_t start_ns) {
  const std::string prefix = kNamePrefix + id.name() + " #";
  for (const std::string& name : ctx.participant_names_seen()) {
    if (name.rfind(prefix, 0) != 0 || name == ctx.name()) continue;
    int other_incarnation = 0;
    long long other_start = 0;
    if (std::sscanf(name.c_str() + prefix.size(), "%d @%lld", &other_incarnation, &other_start) != 2) continue;
    if (other_incarnation > incarnation) return true;
    if (other_incarnation == incarnation && other_start <= start_ns) return true;
  }
  return false;
}

struct Endpoints {
  dds::TopicReader<msg::SensorFrame, dds::Bounded<msg::SensorFramePubSubType>> sensor;
  dds::TopicReader<msg::GameState, msg::GameStatePubSubType> game;
  dds::TopicWriter<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> command;
  dds::TopicWriter<msg::RobotStatus, msg::RobotStatusPubSubType> status;

  Status init(dds::DdsContext& ctx, RobotId id) {
    for (Status s : {sensor.init(ctx, dds::sensor_frame_topic(id), dds::kSensorFrame.reader_profile),
                     game.init(ctx, dds::kGameState.name, dds::kGameState.reader_profile),
                     command.init(ctx, dds::kActuatorCommand.name, dds::kActuatorCommand.writer_profile),
                     status.init(ctx, dds::kRobotStatus.name, dds::kRobotStatus.writer_profile)}) {
      if (!s.ok()) return s;
    }
    return Status::Ok();
  }
};

// The robot's cycle runs in DDS's receive thread, straight from the
// arrival of its SensorFrame (no thread handoff); the main thread only
// says hello until the first frame, watches for the end of the game, and
// enforces the idle timeout.
class RobotLoop {
 public:
  // `team` is null with --teamcomm off.
  // `started` is when the process started (the restart's figures count from it).
  RobotLoop(const RobotNodeOptions& o, RobotBrain& brain, Endpoints& ep, teamcomm::TeamChannel* team,
            Clock::time_point started)
      : o_(o), brain_(brain), ep_(ep), team_(team), started_(started) {}

  int run(dds::DdsContext& ctx) {
    ep_.game.set_on_data(ctx, [this] { take_game_states(); });
    ep_.sensor.set_on_data(ctx, [this] { on_frames(); });
    if (team_) team_->set_on_data(ctx, [this] { take_team_reports(); });
    const int code = loop();
    // No callback may run into this object once run() returns.
    stopping_ = true;
    cv_.notify_all();
    ep_.sensor.close_callbacks();
    ep_.game.close_callbacks();
    if (team_) team_->close_callbacks();
    return code;
  }

 private:
  int loop() {
    // What arrived before the callbacks were set (while the robot looked
    // for a duplicate) is taken now: no callback announces it again.
    if (team_) take_team_reports();
    take_game_states();
    on_frames();
    const auto start = Clock::now();
    std::unique_lock<std::mutex> lock(mu_);
    while (!dds::shutdown_requested() && exit_code_ < 0) {
      if (game_.state == PlayState::kFinished) {
        std::fprintf(stderr, "robot %s: game finished after %lld cycles\n", o_.id.name().c_str(),
                     static_cast<long long>(cycles_));
        exit_code_ = write_timing() ? cli::kExitOk : cli::fail("--timing-out: cannot write " + o_.timing_out, 1);
        break;
      }
      if (frame_pending_ && Clock::now() - last_frame_ > std::chrono::seconds(o_.peer_timeout_s)) {
        exit_code_ = cli::fail("robot " + o_.id.name() + ": tick " + std::to_string(frame_.tick()) +
                                   ": no GameState revision " + std::to_string(frame_.game_revision()) + " within " +
                                   std::to_string(o_.peer_timeout_s) + " s (is the referee running?)",
                               cli::kExitFailed);
        break;
      }
      if (team_start_failed_) {
        exit_code_ = cli::fail("robot " + o_.id.name() + ": the whole team's message endpoints did not match within " +
                                   std::to_string(std::chrono::duration_cast<std::chrono::seconds>(kTeamMatchHold).count()) +
                                   " s: this start failed",
                               cli::kExitFailed);
        break;
      }
      if (o_.incarnation > 0 && last_tick_ < 0 && !frame_pending_ && Clock::now() - last_hello_ > milliseconds(100) &&
          team_may_start()) {
        // A rebooted robot mid-match: the world sends no start probe any
        // more, so say hello until a frame comes (once its team's message
        // endpoints have matched, as at the start).
        say_hello();
        last_hello_ = Clock::now();
      }
      const auto since = last_tick_ < 0 ? start : last_frame_;
      const auto limit = last_tick_ < 0 ? std::chrono::seconds(o_.start_timeout_s) : std::chrono::seconds(o_.peer_timeout_s);
      if (Clock::now() - since > limit) {
        exit_code_ = cli::fail("robot " + o_.id.name() + ": no SensorFrame for " +
                                   std::to_string(std::chrono::duration_cast<std::chrono::seconds>(limit).count()) +
                                   " s (is worldsim running on domain " + std::to_string(o_.domain_id) + "?)",
                               cli::kExitFailed);
        break;
      }
      // A cycle waiting for a teammate's due report runs once it came, or
      // once the wait bound passes (the teammate is then silent:
      // docs/teamcomm.md).
      if (frame_pending_ && team_ && team_->waiting()) {
        team_->give_up_if_overdue(Clock::now());
        try_cycle();
      }
      cv_.wait_for(lock, milliseconds(team_ && team_->waiting() ? 5 : 50));
    }
    return exit_code_ < 0 ? cli::kExitOk : exit_code_;
  }

  // DDS thread (and once from the main thread at the start): newest
  // GameState revision wins. Takes before locking mu_ (take_all's lock
  // order).
  void take_game_states() {
    const std::vector<msg::GameState> samples = ep_.game.take_samples();
    std::lock_guard<std::mutex> lock(mu_);
    for (const msg::GameState& m : samples) {
      GameState g;
      if (!from_msg(m, &g)) {
        std::fprintf(stderr, "error: GameState at tick %d: malformed sample ignored\n", m.tick());
        continue;
      }
      if (g.revision >= game_.revision) game_ = g;
      // The referee works on tick t while robots act on tick t with the
      // revision decided at t-1, so a newer revision may already be here:
      // keep the recent ones and act on exactly the frame's.
      recent_games_[g.revision] = g;
      while (recent_games_.size() > 8) recent_games_.erase(recent_games_.begin());
    }
    try_cycle();
    cv_.notify_all();
  }

  // DDS thread: teammates' reports into the mailbox. A cycle waiting for
  // one of them runs from the main thread: a cycle publishes on the team
  // topic, and DDS would hand that sample back into this callback.
  void take_team_reports() {
    team_->take_reports();
    if (team_->waiting()) cv_.notify_all();
  }

  // DDS thread: files the newest new frame of this robot and runs its cycle
  // as soon as the GameState revision it names is here. Never blocks: the
  // GameState may be delivered by this same DDS thread, so the cycle then
  // runs from take_game_states() instead.
  void on_frames() {
    bool got = false;
    bool probed = false;
    bool asked_again = false;
    msg::SensorFrame newest;
    ep_.sensor.take_all([&](const msg::SensorFrame& f) {
      if (f.robot_id() != o_.id.wire()) return;
      if (f.tick() == -1 && last_tick_ < 0) probed = true;
      if (f.tick() >= 0 && f.tick() == last_tick_) asked_again = true;
      if (f.tick() <= last_tick_) return;
      newest = f;
      got = true;
    });
    // The world's start probe: answer with the hello (worldsim's start
    // handshake), which proves both directions of this robot's data path.
    std::lock_guard<std::mutex> lock(mu_);
    if (probed && !stopping_ && team_may_start()) say_hello();
    if (asked_again && !got && !frame_pending_ && !stopping_) {
      // A restarted world asks again for the tick answered last: the same
      // answer, so the match stays the one it was.
      ep_.command.write(command_);
    }
    if (!got || stopping_) return;
    frame_ = std::move(newest);
    frame_pending_ = true;
    last_frame_ = Clock::now();
    if (!first_frame_at_) first_frame_at_ = last_frame_;
    try_cycle();
  }

  // Under mu_: runs the cycle of the pending frame once its GameState
  // revision has arrived.
  void try_cycle() {
    if (!frame_pending_ || stopping_) return;
    const uint32_t revision = frame_.game_revision();
    const auto game = recent_games_.find(revision);
    if (game == recent_games_.end()) return;
    if (!first_game_at_) first_game_at_ = Clock::now();
    const int64_t t = frame_.tick();
    // Determinism: run tick t only with every active teammate's report due
    // before t (or after the bounded wait for it).
    if (team_ && !team_->ready_for(t, game->second.team(o_.id.team).active, Clock::now())) return;
    frame_pending_ = false;
    std::vector<teamcomm::TeamReport> teammates;
    if (team_) teammates = team_->deliver(t);
    const auto t0 = Clock::now();
    std::string why;
    const RobotTickResult tick = run_robot_tick(o_.id, brain_, frame_, game->second, std::move(teammates), &command_, &why);
    const RobotOutputs& out = tick.outputs;
    const auto cycle_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
    if (!why.empty()) {
      std::fprintf(stderr, "error: SensorFrame for %s at tick %lld: %s; frame ignored\n", o_.id.name().c_str(),
                   static_cast<long long>(t), why.c_str());
    }
    if (dumper_) {
      dumper_->after_step(t, frame_.camera().width_px(), frame_.camera().height_px(), tick.inputs.image, brain_,
                          out.trace);
    }
    ++cycles_;
    brain_ns_ += cycle_ns;
    // The report goes out before the command: the world sends frame t+1
    // only after every command of t, so teammates normally hold it by then.
    if (team_) team_->publish_if_due(last_tick_, t, out.team_report);
    if (!ep_.command.write(command_)) {
      std::fprintf(stderr, "robot %s: tick %lld: cannot publish ActuatorCommand\n", o_.id.name().c_str(),
                   static_cast<long long>(t));
    }
    to_robot_status(o_.id, t, out, static_cast<uint32_t>(cycle_ns), &status_);
    ep_.status.write(status_);
    if (last_tick_ < 0 && o_.incarnation > 0) {
      const auto ms = [this](Clock::time_point at) { return std::chrono::duration<double, std::milli>(at - started_).count(); };
      std::fprintf(stderr,
                   "robot %s: restart %d answers tick %lld, %.0f ms after it started (ready at %.0f ms, first "
                   "frame at %.0f ms, its GameState at %.0f ms)\n",
                   o_.id.name().c_str(), o_.incarnation, static_cast<long long>(t), ms(Clock::now()), ms(looping_at_),
                   ms(*first_frame_at_), ms(*first_game_at_));
    }
    last_tick_ = t;
  }

  // Before the first frame: the hello is said once the whole
  // team's message endpoints have matched (with DDS-Security, once every
  // teammate is authenticated), so that no teammate's report of the first
  // ticks is lost to a handshake still under way. After kTeamMatchHold a
  // first start has failed: the robot never says hello and the main loop
  // exits with an error, so that the supervisor starts the whole match
  // again (nothing is decided before tick 0; launch/supervisor.h). A
  // rebooted robot answers anyway: its match is under way, and a teammate
  // that never comes is counted silent by the team channel, as in any
  // match. Under mu_ (the frame callback's start probes, or a rebooted
  // robot's loop); it takes only the team channel's own lock besides.
  bool team_may_start() {
    if (!team_ || team_->whole_team_matched()) return true;
    const auto now = Clock::now();
    if (!team_hold_since_) team_hold_since_ = now;
    if (now - *team_hold_since_ < kTeamMatchHold) return false;
    if (o_.incarnation == 0) {
      team_start_failed_ = true;
      return false;
    }
    if (!team_hold_given_up_) {
      team_hold_given_up_ = true;
      std::fprintf(stderr, "robot %s: the whole team's message endpoints did not match within %lld s; starting anyway\n",
                   o_.id.name().c_str(), static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(kTeamMatchHold).count()));
    }
    return true;
  }

  void say_hello() {
    msg::ActuatorCommand hello;
    to_actuator_command(o_.id, -1, RobotOutputs{}, &hello);
    ep_.command.write(hello);
  }

  bool write_timing() const {
    if (o_.timing_out.empty()) return true;
    std::ofstream out(o_.timing_out);
    out << "{\"cycles\": " << cycles_ << ", \"brain_us_per_cycle\": "
        << (cycles_ > 0 ? brain_ns_ / 1e3 / static_cast<double>(cycles_) : 0.0);
    if (team_) out << ", \"teamcomm\": " << team_->stats_json();
    out << "}\n";
    return static_cast<bool>(out);
  }

  const RobotNodeOptions& o_;
  RobotBrain& brain_;
  Endpoints& ep_;
  teamcomm::TeamChannel* team_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::atomic<bool> stopping_{false};
  int exit_code_ = -1;
  GameState game_;                          // the newest, for the end of the game
  std::map<uint32_t, GameState> recent_games_;  // by revision
  std::atomic<int64_t> last_tick_{-1};
  Clock::time_point last_frame_{};
  Clock::time_point last_hello_{};
  static constexpr std::chrono::seconds kTeamMatchHold{20};
  std::optional<Clock::time_point> team_hold_since_;  // the first probe that found the team unmatched
  bool team_hold_given_up_ = false;
  bool team_start_failed_ = false;  // a first start whose team never matched: the main loop exits
  const Clock::time_point started_;
  const Clock::time_point looping_at_ = Clock::now();
  std::optional<Clock::time_point> first_frame_at_;  // of a pending frame: mu_
  std::optional<Clock::time_point> first_game_at_;   // a pending frame's GameState first here: mu_
  int64_t cycles_ = 0;
  int64_t brain_ns_ = 0;
  msg::SensorFrame frame_;      // the newest frame; guarded by mu_
  bool frame_pending_ = false;  // frame_ waits for its GameState revision
  msg::ActuatorCommand command_;
  msg::RobotStatus status_;
  // --dump: every N-th frame as a PNG (robot/perception/figure/frame_dumper.h).
  std::unique_ptr<figure::FrameDumper> dumper_ =
      o_.dump_dir.empty() ? nullptr : std::make_unique<figure::FrameDumper>(o_.dump_dir, o_.dump_every, o_.id.name());
};

}  // namespace

int run_robot_node(const RobotNodeOptions& o) {
  const Clock::time_point started = Clock::now();
  dds::install_shutdown_handlers();
  auto team_path = team_config_path(o.config_dir, o.team_config);
  if (!team_path) return cli::fail("--team-config: " + team_path.status().message());
  auto team = TeamConfig::load(*team_path);
  if (!team) return cli::fail(team.status());
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return cli::fail(field.status());
  auto model = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!model) return cli::fail(model.status());
  auto robot_distance = load_robot_distance(robot_distance_path(o.config_dir));
  if (!robot_distance) return cli::fail(robot_distance.status());
  auto colour_table =
      vision::load_colour_table(o.colour_table.empty() ? vision::default_colour_table_path() : o.colour_table);
  if (!colour_table) return cli::fail("--colour-table: " + colour_table.status().message());
  if (!o.dump_dir.empty()) {
    if (Status s = figure::FrameDumper(o.dump_dir, o.dump_every, o.id.name()).open(); !s.ok()) return cli::fail(s);
  }

  const int64_t start_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, participant_name(o.id, o.incarnation, start_ns),
                                     dds::participant_id_for(static_cast<int>(o.id.wire()), o.incarnation));
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  // The endpoints come first, so that their discovery runs while this
  // robot looks for an older one with its identity: they only read until
  // the loop starts, and a duplicate leaves without having written.
  Endpoints ep;
  if (Status s = ep.init(**ctx, o.id); !s.ok()) return cli::fail(s, cli::kExitFailed);
  RobotBrain brain(o.id, *team, *model, *field, *robot_distance, o.seed);
  brain.set_colour_table(*colour_table);
  // A rebooted robot knows nothing of where it was put back.
  if (o.incarnation > 0) brain.start_unplaced();
  std::unique_ptr<teamcomm::TeamChannel> team_link;  // --teamcomm off: none, no topic at all
  if (o.teamcomm) {
    team_link = std::make_unique<teamcomm::TeamChannel>(
        o.id, teamcomm::MailboxPolicy::from(team->teamcomm, *field), milliseconds(o.teamcomm_wait_ms));
    if (Status s = team_link->init(**ctx); !s.ok()) return cli::fail(s, cli::kExitFailed);
  }
  // Give discovery a moment to show an older robot with our identity. A
  // restart looks only briefly: the launcher saw its predecessor die, and
  // every millisecond here is a millisecond off the field.
  const int looks = o.incarnation > 0 ? 2 : 10;
  for (int i = 0; i < looks && !dds::shutdown_requested(); ++i) {
    std::this_thread::sleep_for(milliseconds(60));
    if (duplicate_running(**ctx, o.id, o.incarnation, start_ns)) {
      return cli::fail("robot " + o.id.name() + ": a robot " + o.id.name() + " is already running on domain " +
                       std::to_string(o.domain_id) + "; refusing to start a second one");
    }
  }
  RobotLoop loop(o, brain, ep, team_link.get(), started);
  return loop.run(**ctx);
}

}  // namespace legged::robot
