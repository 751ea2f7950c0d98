#include "worldsim/app/world_node.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <cstdio>
#include <map>
#include <thread>
#include <vector>

#include "actuatorPubSubTypes.h"
#include "common/cli/cli_support.h"
#include "common/config/robot_model.h"
#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/dds/topics.h"
#include "common/field/field_model.h"
#include "sensorPubSubTypes.h"
#include "worldPubSubTypes.h"
#include "worldsim/app/msg_convert.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/app/tick_timing.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/world_scene.h"
#include "worldsim/physics/world.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::worldsim {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

constexpr auto kPollSlice = milliseconds(50);
// Consecutive unanswered ticks after which the world stops waiting for a
// robot (the referee marks it inactive after its own count).
constexpr int kAbsentAfterMisses = 3;

struct Endpoints {
  std::array<dds::TopicWriter<msg::SensorFrame, dds::Bounded<msg::SensorFramePubSubType>>, kMaxRobots> sensor;
  dds::TopicWriter<msg::WorldTruth, dds::Bounded<msg::WorldTruthPubSubType>> truth;
  dds::TopicReader<msg::ActuatorCommand, msg::ActuatorCommandPubSubType> command;
  dds::TopicReader<msg::WorldControl, msg::WorldControlPubSubType> control;

  Status init(dds::DdsContext& ctx, int robots) {
    for (int id = 0; id < robots; ++id) {
      Status s = sensor[id].init(ctx, dds::sensor_frame_topic(*RobotId::from_wire(id)), dds::kSensorFrame.writer_profile);
      if (!s.ok()) return s;
    }
    for (Status s : {truth.init(ctx, dds::kWorldTruth.name, dds::kWorldTruth.writer_profile),
                     command.init(ctx, dds::kActuatorCommand.name, dds::kActuatorCommand.reader_profile),
                     control.init(ctx, dds::kWorldControl.name, dds::kWorldControl.reader_profile)}) {
      if (!s.ok()) return s;
    }
    return Status::Ok();
  }
};


class WorldLoop {
 public:
  WorldLoop(const WorldNodeOptions& o, const WorldDef& def, CameraMode camera)
      : o_(o), world_(def), frames_(world_, camera, o.image_camera) {}
  // The callbacks use members declared after ep_: stop them first.
  ~WorldLoop() {
    ep_.command.close_callbacks();
    ep_.control.close_callbacks();
  }

  int run(dds::DdsContext& ctx) {
    if (Status s = ep_.init(ctx, o_.robots); !s.ok()) return cli::fail(s, cli::kExitFailed);
    if (!wait_for_peers(ctx)) return cli::kExitFailed;
    const auto start = Clock::now();
    while (!dds::shutdown_requested()) {
      const int64_t t = world_.tick();
      msg::WorldTruth truth;
      fill_world_truth(world_, answered_, controls_applied_, &truth);
      if (!ep_.truth.write(truth)) return cli::fail("worldsim: tick " + std::to_string(t) + ": cannot publish WorldTruth", 1);

      // The referee (rules on truth(t)) and the robots (cycle on frame(t))
      // work at the same time; the world waits for both, then applies the
      // referee's controls and steps. Robots see a GameState decision one
      // tick after it was made, like a real game controller's latency.
      const auto t0 = Clock::now();
      expect_commands(t);
      publish_sensor_frames();
      const auto t1 = Clock::now();
      collect_commands(t);
      const auto t2 = Clock::now();
      if (!apply_controls_until_tick_done(t)) {
        if (dds::shutdown_requested()) break;
        return cli::fail("worldsim: tick " + std::to_string(t) + ": the referee did not answer within " +
                             std::to_string(o_.referee_timeout_ms) + " ms",
                         cli::kExitFailed);
      }
      const auto t3 = Clock::now();
      if (ended_) {
        std::fprintf(stderr, "worldsim: match ended by the referee at tick %lld\n", static_cast<long long>(t));
        return timing_.write(o_.timing_out) ? cli::kExitOk : cli::fail("--timing-out: cannot write " + o_.timing_out, 1);
      }
      world_.step(commands_);
      timing_.add(t0, t1, t2, t3, Clock::now());
      if (o_.realtime) {
        std::this_thread::sleep_until(start + milliseconds(40 * (world_.tick())));
      }
    }
    std::fprintf(stderr, "worldsim: stopped by signal at tick %lld\n", static_cast<long long>(world_.tick()));
    return cli::kExitOk;
  }

 private:
  // The start handshake. Until each peer has answered, the world sends it a
  // probe (tick -1) every kPollSlice: a SensorFrame to each robot, which
  // answers with its hello (ActuatorCommand tick -1), and a WorldTruth to
  // the referee, which answers with its first GameState and TICK_DONE(-1).
  // An answer proves that both directions of that peer's data path carry
  // samples. A reader that has only just matched may miss the first sample
  // its writer sends (Fast DDS sets a data-sharing reader up in its
  // listener thread, after the match is reported), so "matched" alone is
  // not enough: with probes no sample of tick 0 is lost.
  bool wait_for_peers(dds::DdsContext& ctx) {
    const auto deadline = Clock::now() + std::chrono::seconds(o_.start_timeout_s);
    ep_.command.set_on_data(ctx, [this] { on_commands(); });
    ep_.control.set_on_data(ctx, [this] { on_controls(); });
    on_commands();
    on_controls();
    std::array<bool, kMaxRobots> hello{};
    bool referee = false;
    while (Clock::now() < deadline && !dds::shutdown_requested()) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        hello = hello_;
      }
      referee = referee || apply_controls_through_tick_done(-1);
      const int hellos = static_cast<int>(std::count(hello.begin(), hello.begin() + o_.robots, true));
      if (referee && hellos == o_.robots) {
        std::fprintf(stderr, "worldsim: referee and %d robots ready on domain %d, kick-off\n", hellos, o_.domain_id);
        return true;
      }
      send_probes(hello, referee);
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait_for(lock, kPollSlice);
    }
    if (!dds::shutdown_requested()) {
      std::string missing;
      for (int id = 0; id < o_.robots; ++id) {
        if (!hello[id]) missing += " " + RobotId::from_wire(id)->name();
      }
      cli::fail("worldsim: not every process appeared within " + std::to_string(o_.start_timeout_s) + " s" +
                    (referee ? "" : " (no referee)") + (missing.empty() ? "" : "; missing robots:" + missing),
                cli::kExitFailed);
    }
    return false;
  }

  // One probe (tick -1) to each peer that has not answered yet.
  void send_probes(const std::array<bool, kMaxRobots>& hello, bool referee) {
    if (!referee && ep_.truth.matched() > 0) {
      msg::WorldTruth probe;
      probe.tick(-1);
      ep_.truth.write(probe);
    }
    for (int id = 0; id < o_.robots; ++id) {
      if (hello[id] || ep_.sensor[id].matched() < 1) continue;
      msg::SensorFrame probe;
      probe.robot_id(static_cast<uint16_t>(id));
      probe.tick(-1);
      ep_.sensor[id].write(probe);
    }
  }

  // DDS thread: files the referee's controls by seq number and wakes the
  // main thread when the TICK_DONE it waits for (or the END) is among the
  // controls that are next in order.
  void on_controls() {
    const std::vector<msg::WorldControl> controls = ep_.control.take_samples();  // before mu_: take_all's lock order
    std::lock_guard<std::mutex> lock(mu_);
    for (const msg::WorldControl& c : controls) {
      if (c.seq() > controls_applied_) pending_[c.seq()] = c;
    }
    if (controls_ready_locked(collecting_tick_)) cv_.notify_all();
  }

  // Under mu_: true when the controls next in seq order reach the referee's
  // TICK_DONE for `tick`, or the END of the match.
  bool controls_ready_locked(int64_t tick) const { return next_controls_reach_locked(tick, true); }
  // Under mu_: true when the controls next in seq order reach the END.
  bool end_ready_locked() const { return next_controls_reach_locked(0, false); }

  bool next_controls_reach_locked(int64_t tick, bool or_tick_done) const {
    uint32_t next = controls_applied_ + 1;
    for (auto it = pending_.find(next); it != pending_.end() && it->first == next; ++it, ++next) {
      const msg::WorldControl& c = it->second;
      if (c.type() == msg::CONTROL_END) return true;
      if (or_tick_done && c.type() == msg::CONTROL_TICK_DONE && c.tick() == tick) return true;
    }
    return false;
  }

  // Main thread: applies, in seq order, the controls that have arrived, up
  // to and including the referee's TICK_DONE for `tick`. True once that
  // TICK_DONE is applied (or the END is).
  bool apply_controls_through_tick_done(int64_t tick) {
    std::vector<msg::WorldControl> next;
    {
      std::lock_guard<std::mutex> lock(mu_);
      while (!pending_.empty() && pending_.begin()->first == controls_applied_ + 1) {
        next.push_back(pending_.begin()->second);
        pending_.erase(pending_.begin());
        controls_applied_ = next.back().seq();
        const auto& c = next.back();
        if (c.type() == msg::CONTROL_END || (c.type() == msg::CONTROL_TICK_DONE && c.tick() == tick)) break;
      }
    }
    bool done = false;
    for (const msg::WorldControl& c : next) {
      if (c.type() == msg::CONTROL_TICK_DONE) {
        game_revision_ = c.game_revision();
        done = done || c.tick() == tick;
        continue;
      }
      apply(c);
      done = done || ended_;
    }
    return done;
  }

  // Waits (bounded by referee_timeout_ms) for the referee's TICK_DONE for
  // `tick`, then applies the controls through it.
  bool apply_controls_until_tick_done(int64_t tick) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait_for(lock, milliseconds(o_.referee_timeout_ms),
                   [&] { return controls_ready_locked(tick) || dds::shutdown_requested(); });
    }
    return apply_controls_through_tick_done(tick);
  }

  void apply(const msg::WorldControl& c) {
    const bool valid_robot = c.robot_id() < kMaxRobots;
    const Pose2D pose{c.pose().x_m(), c.pose().y_m(), c.pose().heading_rad()};
    switch (c.type()) {
      case msg::CONTROL_PLACE_ROBOT:
        if (valid_robot) world_.place_robot(c.robot_id(), pose);
        break;
      case msg::CONTROL_PLACE_BALL:
        world_.place_ball(pose.position());
        break;
      case msg::CONTROL_PAUSE:
        world_.set_paused(true);
        break;
      case msg::CONTROL_RESUME:
        world_.set_paused(false);
        break;
      case msg::CONTROL_SET_ACTIVE:
        if (valid_robot) world_.set_active(c.robot_id(), c.active());
        break;
      case msg::CONTROL_END:
        ended_ = true;
        break;
      case msg::CONTROL_TICK_DONE:
        break;
    }
  }

  void publish_sensor_frames() {
    const Scene scene = scene_of(world_);
    for (int id = 0; id < o_.robots; ++id) {
      frames_.fill(scene, id, game_revision_, &frame_);
      if (!ep_.sensor[id].write(frame_)) {
        std::fprintf(stderr, "worldsim: tick %lld: cannot publish SensorFrame for %s\n",
                     static_cast<long long>(world_.tick()), RobotId::from_wire(id)->name().c_str());
      }
    }
  }

  // DDS thread: files each robot's command for the tick being collected;
  // wakes the main thread once, when the last one arrives.
  void on_commands() {
    const std::vector<msg::ActuatorCommand> commands = ep_.command.take_samples();  // before mu_: take_all's lock order
    std::lock_guard<std::mutex> lock(mu_);
    for (const msg::ActuatorCommand& c : commands) {
      const int id = c.robot_id();
      if (id >= o_.robots) continue;
      if (c.tick() == -1) hello_[id] = true;
      if (c.tick() != collecting_tick_ || got_[id]) continue;
      got_[id] = true;
      if (!absent_[id]) ++have_present_;
      std::string why;
      if (auto rc = to_robot_command(c, &why)) {
        commands_[id] = *rc;
      } else {
        std::fprintf(stderr, "error: ActuatorCommand from %s at tick %d: %s; standing still\n",
                     RobotId::from_wire(id)->name().c_str(), c.tick(), why.c_str());
      }
    }
    if (have_present_ >= present_) cv_.notify_all();
  }

  // Gathers ActuatorCommand(t) from every robot, waiting at most
  // tick_timeout_ms for the slowest; a missing one stands still. A robot
  // that missed kAbsentAfterMisses ticks in a row is absent: the world stops
  // waiting for it (so a hung robot does not cost every tick the timeout)
  // but still takes its command when it comes with the others', and it is
  // present again from its first answer.
  void collect_commands(int64_t t) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_until(lock, Clock::now() + milliseconds(o_.tick_timeout_ms),
                   [&] {
                     return have_present_ >= present_ || end_ready_locked() || dds::shutdown_requested();
                   });
    // The referee has ended the match: robots that stopped at the final
    // whistle are not missing.
    if (end_ready_locked()) return;
    for (int id = 0; id < o_.robots; ++id) {
      answered_[id] = got_[id];
      misses_[id] = got_[id] ? 0 : misses_[id] + 1;
      if (!got_[id] && !absent_[id]) {
        std::fprintf(stderr, "worldsim: tick %lld: no command from %s within %d ms; it stands still\n",
                     static_cast<long long>(t), RobotId::from_wire(id)->name().c_str(), o_.tick_timeout_ms);
      }
      const bool absent = misses_[id] >= kAbsentAfterMisses;
      if (absent != absent_[id]) {
        std::fprintf(stderr, "worldsim: tick %lld: %s is %s\n", static_cast<long long>(t),
                     RobotId::from_wire(id)->name().c_str(),
                     absent ? "absent: not waited for until it answers again" : "answering again");
      }
      absent_[id] = absent;
    }
    for (int id = o_.robots; id < kMaxRobots; ++id) answered_[id] = false;
  }

  // Opens collection for tick t (before its frames go out, so no answer
  // can arrive unexpected).
  void expect_commands(int64_t t) {
    std::lock_guard<std::mutex> lock(mu_);
    collecting_tick_ = t;
    got_ = {};
    have_present_ = 0;
    present_ = 0;
    for (int id = 0; id < o_.robots; ++id) present_ += absent_[id] ? 0 : 1;
    for (auto& c : commands_) c = RobotCommand{};
  }

  const WorldNodeOptions& o_;
  World world_;
  SensorFrameRenderer frames_;  // blobs or image, per robot
  Endpoints ep_;
  std::array<RobotCommand, kMaxRobots> commands_{};
  std::array<bool, kMaxRobots> answered_{{true, true, true, true, true, true}};
  std::map<uint32_t, msg::WorldControl> pending_;
  // Shared with the DDS thread that files commands (on_commands).
  std::mutex mu_;
  std::condition_variable cv_;
  int64_t collecting_tick_ = -2;
  std::array<bool, kMaxRobots> got_{};
  std::array<bool, kMaxRobots> absent_{};
  std::array<int, kMaxRobots> misses_{};
  int present_ = 0;       // robots waited for this tick
  int have_present_ = 0;  // of them, answered
  std::array<bool, kMaxRobots> hello_{};
  uint32_t controls_applied_ = 0;
  uint32_t game_revision_ = 0;
  bool ended_ = false;
  msg::SensorFrame frame_;
  TickTiming timing_;
};

}  // namespace

int run_world_node(const WorldNodeOptions& o) {
  dds::install_shutdown_handlers();
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return cli::fail(field.status());
  auto robot = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!robot) return cli::fail(robot.status());
  PhysicsDef physics;
  physics.legs_move_bodies = o.legs;
  WorldDef def{*field, *robot, physics, o.seed};
  const auto camera = parse_camera_mode(o.camera_mode);
  if (!camera) return cli::fail("--camera: unknown mode '" + o.camera_mode + "' (image or blobs)");

  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, "legged worldsim");
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  WorldLoop loop(o, def, *camera);
  return loop.run(**ctx);
}

}  // namespace legged::worldsim
