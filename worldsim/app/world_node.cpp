#include "worldsim/app/world_node.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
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
#include "worldsim/app/node_journal.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/app/tick_timing.h"
#include "worldsim/camera/world_scene.h"
#include "worldsim/journal/world_journal.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

constexpr auto kPollSlice = milliseconds(50);
// How often an unanswered output is published again: WorldTruth while the
// referee's TICK_DONE is awaited, and after a resume the tick's frames to
// the robots that have not answered yet.
constexpr auto kResendPeriod = milliseconds(100);
// How long after a resume robots are waited for up to half of
// --peer-timeout-s, not --tick-timeout-ms: until the dead world's readers
// are unmatched (the profile's 10 s lease, plus margin), a robot's command
// write can stall on them for a second or two (Fast DDS checks a dead
// peer's shared-memory port), and in the undisturbed match that robot would
// have answered. Only how long the world waits changes, never what it does
// with an answer.
constexpr auto kPatienceAfterResume = std::chrono::seconds(12);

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
  WorldLoop(const WorldNodeOptions& o, const WorldDef& def, CameraMode camera, MatchHeader header)
      : o_(o), header_(std::move(header)), world_(def), renderer_(world_, camera, o.image_camera) {}
  // The callbacks use members declared after ep_: stop them first.
  ~WorldLoop() {
    ep_.command.close_callbacks();
    ep_.control.close_callbacks();
  }

  int run(dds::DdsContext& ctx) {
    if (Status s = ep_.init(ctx, o_.robots); !s.ok()) return cli::fail(s, cli::kExitFailed);
    bool resumed = false;
    if (!o_.journal_path.empty()) {
      if (const int code = open_journal(&resumed); code >= 0) return code;
    }
    ep_.command.set_on_data(ctx, [this] { on_commands(); });
    ep_.control.set_on_data(ctx, [this] { on_controls(); });
    on_commands();
    on_controls();
    if (resumed) {
      if (!wait_for_readers_after_resume()) return dds::shutdown_requested() ? cli::kExitOk : cli::kExitFailed;
    } else {
      TickInputs prelude;  // tick -1: the controls through TICK_DONE(-1)
      if (!wait_for_peers(&prelude)) return dds::shutdown_requested() ? cli::kExitOk : cli::kExitFailed;
      if (!journal_and_apply(prelude)) return cli::kExitFailed;
    }
    bool resend_frames = resumed;
    if (resumed) patient_until_ = Clock::now() + kPatienceAfterResume;
    const auto start = Clock::now() - milliseconds(40 * world_.tick());
    while (!dds::shutdown_requested() && !state_.ended) {
      const int64_t t = world_.tick();
      fill_world_truth(world_, state_.presence.answered, state_.controls_applied, state_.game_revision, &truth_);
      publish_truth();

      // The referee (rules on truth(t)) and the robots (cycle on frame(t))
      // work at the same time; the world waits for both, then applies the
      // referee's controls and steps. Robots see a GameState decision one
      // tick after it was made, like a real game controller's latency.
      const auto t0 = Clock::now();
      expect_commands(t);
      publish_sensor_frames();
      const auto t1 = Clock::now();
      TickInputs inputs;
      inputs.tick = t;
      collect_commands(t, resend_frames, &inputs);
      resend_frames = false;
      const auto t2 = Clock::now();
      if (!wait_for_tick_done(t)) {
        if (dds::shutdown_requested()) break;
        return cli::fail("worldsim: tick " + std::to_string(t) + ": the referee did not answer within " +
                             std::to_string(o_.peer_timeout_s) + " s (--peer-timeout-s; " + pending_summary() + ")",
                         cli::kExitFailed);
      }
      take_controls_through_tick_done(t, &inputs.controls);
      inputs.presence = state_.presence;
      const auto t3 = Clock::now();
      if (!journal_and_apply(inputs)) return cli::kExitFailed;
      timing_.add(t0, t1, t2, t3, Clock::now());
      timing_.add_journal(t3, journaled_at_);
      if (o_.realtime && !state_.ended) std::this_thread::sleep_until(start + milliseconds(40 * (world_.tick())));
    }
    if (!state_.ended) {
      std::fprintf(stderr, "worldsim: stopped by signal at tick %lld\n", static_cast<long long>(world_.tick()));
      return cli::kExitOk;
    }
    std::fprintf(stderr, "worldsim: match ended by the referee at tick %lld\n", static_cast<long long>(world_.tick()));
    return timing_.write(o_.timing_out) ? cli::kExitOk : cli::fail("--timing-out: cannot write " + o_.timing_out, 1);
  }

 private:
  // --journal: creates the journal, or with --resume rebuilds the world
  // from it. Returns an exit code to stop with, or -1 to go on; *resumed
  // tells whether the world goes on mid-match (a journal with only its
  // header goes through the start handshake again).
  int open_journal(bool* resumed) {
    const std::string& path = o_.journal_path;
    auto opened = open_node_journal(path, o_.resume, header_, &world_, [this](const World&, const TickInputs&) {
      renderer_.advance_without_rendering(o_.robots);
    });
    if (!opened) return cli::fail((o_.resume ? "--resume: " : "--journal: ") + opened.status().message());
    journal_ = std::move(opened->writer);
    if (!opened->replayed) return -1;
    const ReplayedJournal& r = *opened->replayed;
    state_ = r.state;
    taken_seq_ = state_.controls_applied;
    if (state_.ended) {
      std::fprintf(stderr, "worldsim: --resume: %s: the match ended at tick %lld; nothing to resume\n", path.c_str(),
                   static_cast<long long>(*r.last_tick));
      return cli::kExitOk;
    }
    *resumed = r.last_tick.has_value();
    std::fprintf(stderr, "worldsim: --resume: %s: %lld tick records replayed in %.0f ms%s; %s\n", path.c_str(),
                 static_cast<long long>(r.tick_records), opened->replay_ms, opened->torn_tail ? " (torn tail cut)" : "",
                 *resumed ? ("going on at tick " + std::to_string(world_.tick())).c_str()
                          : "no tick yet: starting with the handshake");
    return -1;
  }

  // Journals the tick's inputs (write-ahead: flushed before anything of the
  // next tick is stepped or published), then applies them.
  bool journal_and_apply(const TickInputs& inputs) {
    if (journal_) {
      if (Status s = journal_->write(inputs); !s.ok()) {
        cli::fail("--journal: tick " + std::to_string(inputs.tick) + ": " + s.message(), cli::kExitFailed);
        return false;
      }
    }
    journaled_at_ = Clock::now();
    std::vector<std::pair<int, std::string>> refused;
    apply_tick(inputs, &world_, &state_, &refused);
    for (const auto& [id, why] : refused) {
      std::fprintf(stderr, "error: ActuatorCommand from %s at tick %lld: %s; standing still\n",
                   RobotId::from_wire(id)->name().c_str(), static_cast<long long>(inputs.tick), why.c_str());
    }
    return true;
  }

  // The start handshake. Until each peer has answered, the world sends it a
  // probe (tick -1) every kPollSlice: a SensorFrame to each robot, which
  // answers with its hello (ActuatorCommand tick -1), and a WorldTruth to
  // the referee, which answers with its first GameState and TICK_DONE(-1).
  // An answer proves that both directions of that peer's data path carry
  // samples. A reader that has only just matched may miss the first sample
  // its writer sends (Fast DDS sets a data-sharing reader up in its
  // listener thread, after the match is reported), so "matched" alone is
  // not enough: with probes no sample of tick 0 is lost. The referee's
  // controls through TICK_DONE(-1) go into `prelude`.
  bool wait_for_peers(TickInputs* prelude) {
    const auto deadline = Clock::now() + std::chrono::seconds(o_.start_timeout_s);
    std::array<bool, kMaxRobots> hello{};
    bool referee = false;
    while (Clock::now() < deadline && !dds::shutdown_requested()) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        hello = hello_;
      }
      referee = referee || take_controls_through_tick_done(-1, &prelude->controls);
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

  // After a resume the peers wait mid-match, for this tick's outputs; there
  // is no handshake, but a sample written before its reader matched would
  // be lost: wait (bounded by --peer-timeout-s) until the referee's
  // WorldTruth reader has matched, and then at most one tick timeout more
  // for the SensorFrame readers of the robots that are waited for.
  bool wait_for_readers_after_resume() {
    const auto start = Clock::now();
    std::optional<Clock::time_point> referee_at;
    while (!dds::shutdown_requested()) {
      const auto now = Clock::now();
      bool robots = true;
      for (int id = 0; id < o_.robots; ++id) {
        if (!state_.presence.absent[id] && ep_.sensor[id].matched() < 1) robots = false;
      }
      if (!referee_at && ep_.truth.matched() > 0) referee_at = now;
      if (referee_at && (robots || now - *referee_at > milliseconds(o_.tick_timeout_ms))) {
        std::fprintf(stderr, "worldsim: --resume: peers matched after %.0f ms\n",
                     std::chrono::duration<double, std::milli>(now - start).count());
        return true;
      }
      if (now - start > std::chrono::seconds(o_.peer_timeout_s)) {
        cli::fail("worldsim: --resume: the referee did not appear within " + std::to_string(o_.peer_timeout_s) +
                      " s (--peer-timeout-s)",
                  cli::kExitFailed);
        return false;
      }
      std::this_thread::sleep_for(milliseconds(10));
    }
    return false;
  }

  // DDS thread: files the referee's controls by seq number and wakes the
  // main thread when the TICK_DONE it waits for (or the END) is among the
  // controls that are next in order. Controls already taken (a restarted
  // world gets the referee's history again; a referee sent the truth again
  // publishes that tick's controls again, same seq) are dropped.
  void on_controls() {
    const std::vector<msg::WorldControl> controls = ep_.control.take_samples();  // before mu_: take_all's lock order
    std::lock_guard<std::mutex> lock(mu_);
    for (const msg::WorldControl& c : controls) {
      if (c.seq() > taken_seq_) pending_[c.seq()] = c;
    }
    if (controls_ready_locked(collecting_tick_)) cv_.notify_all();
  }

  // Under mu_: true when the controls next in seq order reach the referee's
  // TICK_DONE for `tick`, or the END of the match.
  bool controls_ready_locked(int64_t tick) const { return next_controls_reach_locked(tick, true); }
  // Under mu_: true when the controls next in seq order reach the END.
  bool end_ready_locked() const { return next_controls_reach_locked(0, false); }

  bool next_controls_reach_locked(int64_t tick, bool or_tick_done) const {
    uint32_t next = taken_seq_ + 1;
    for (auto it = pending_.find(next); it != pending_.end() && it->first == next; ++it, ++next) {
      const msg::WorldControl& c = it->second;
      if (c.type() == msg::CONTROL_END) return true;
      if (or_tick_done && c.type() == msg::CONTROL_TICK_DONE && c.tick() == tick) return true;
    }
    return false;
  }

  // Main thread: moves, in seq order, the controls that have arrived to
  // `out`, up to and including the referee's TICK_DONE for `tick` (or the
  // END). True once that TICK_DONE (or the END) is among them.
  bool take_controls_through_tick_done(int64_t tick, std::vector<ControlInput>* out) {
    std::lock_guard<std::mutex> lock(mu_);
    while (!pending_.empty() && pending_.begin()->first == taken_seq_ + 1) {
      const msg::WorldControl c = pending_.begin()->second;
      pending_.erase(pending_.begin());
      taken_seq_ = c.seq();
      out->push_back(control_input_of(c));
      if (c.type() == msg::CONTROL_END || (c.type() == msg::CONTROL_TICK_DONE && c.tick() == tick)) return true;
    }
    return false;
  }

  // Waits (bounded by --peer-timeout-s) until the controls through the
  // referee's TICK_DONE for `tick` (or its END) are in. While it waits, it
  // publishes WorldTruth(tick) again every kResendPeriod: a referee that
  // restarted asks for it.
  bool wait_for_tick_done(int64_t tick) {
    const auto give_up = Clock::now() + std::chrono::seconds(o_.peer_timeout_s);
    std::unique_lock<std::mutex> lock(mu_);
    while (!controls_ready_locked(tick) && !dds::shutdown_requested()) {
      const auto now = Clock::now();
      if (now >= give_up) return false;
      if (now >= truth_at_ + kResendPeriod) {
        lock.unlock();
        publish_truth();
        lock.lock();
        continue;
      }
      cv_.wait_until(lock, std::min(give_up, truth_at_ + kResendPeriod),
                     [&] { return controls_ready_locked(tick) || dds::shutdown_requested(); });
    }
    return controls_ready_locked(tick);
  }

  // What the world holds of the referee's controls, for an error message.
  std::string pending_summary() {
    std::lock_guard<std::mutex> lock(mu_);
    std::string out = "controls applied through seq " + std::to_string(taken_seq_) + ", " +
                      std::to_string(pending_.size()) + " later ones held";
    if (!pending_.empty()) {
      const msg::WorldControl& first = pending_.begin()->second;
      out += ", the first seq " + std::to_string(first.seq()) + " of tick " + std::to_string(first.tick());
    }
    return out;
  }

  void publish_truth() {
    truth_at_ = Clock::now();
    if (!ep_.truth.write(truth_)) {
      std::fprintf(stderr, "worldsim: tick %d: cannot publish WorldTruth\n", truth_.tick());
    }
  }

  // Renders every robot's frame of the tick into its own buffer (kept for
  // the tick: a restarted robot's hello or a resume sends it again).
  void publish_sensor_frames() {
    const Scene scene = scene_of(world_);
    for (int id = 0; id < o_.robots; ++id) {
      renderer_.fill(scene, id, state_.game_revision, &frames_[id]);
      publish_frame(id);
    }
  }

  void publish_frame(int id) {
    if (!ep_.sensor[id].write(frames_[id])) {
      std::fprintf(stderr, "worldsim: tick %lld: cannot publish SensorFrame for %s\n",
                   static_cast<long long>(world_.tick()), RobotId::from_wire(id)->name().c_str());
    }
  }

  // DDS thread: files each robot's command for the tick being collected;
  // wakes the main thread once, when the last one waited for arrives, or
  // when a robot says hello mid-match (it was restarted: it gets its frame
  // of this tick again).
  void on_commands() {
    const std::vector<msg::ActuatorCommand> commands = ep_.command.take_samples();  // before mu_: take_all's lock order
    std::lock_guard<std::mutex> lock(mu_);
    bool wake = false;
    for (const msg::ActuatorCommand& c : commands) {
      const int id = c.robot_id();
      if (id >= o_.robots) continue;
      if (c.tick() == -1) {
        hello_[id] = true;
        if (collecting_) {
          hello_again_[id] = true;
          wake = true;
        }
        continue;
      }
      if (!collecting_ && c.tick() == collecting_tick_ && !got_[id]) late_[id] = true;  // alive: wait for it next tick
      if (!collecting_ || c.tick() != collecting_tick_ || got_[id]) continue;
      got_[id] = true;
      wire_[id] = wire_command_of(c);
      if (waited_[id]) ++have_present_;
    }
    if (wake || have_present_ >= present_) cv_.notify_all();
  }

  // Opens collection for tick t (before its frames go out, so no answer
  // can arrive unexpected).
  void expect_commands(int64_t t) {
    std::lock_guard<std::mutex> lock(mu_);
    collecting_tick_ = t;
    collecting_ = true;
    got_ = {};
    hello_again_ = {};
    have_present_ = 0;
    present_ = 0;
    for (int id = 0; id < kMaxRobots; ++id) {
      waited_[id] = id < o_.robots && (!state_.presence.absent[id] || late_[id]);
      present_ += waited_[id] ? 1 : 0;
    }
    late_ = {};
  }

  // Gathers ActuatorCommand(t) into inputs->commands, waiting at most
  // tick_timeout_ms for the slowest robot that is waited for; a missing one
  // stands still. A robot that missed a tick (kAbsentAfterMisses) is
  // absent: the world stops waiting for it (so a dead or stopped robot costs
  // one timeout, not one per tick) but still takes its command when it
  // comes with the others', and it is waited for again from its first
  // answer, or from the tick after one that came too late. Collection closes when this returns: a later command for t is
  // dropped, so what the world steps with is what it journals. While it
  // waits it serves restarted robots' hellos, publishes WorldTruth(t) again
  // every kResendPeriod while the referee has not answered, and with
  // `resend_frames` (the first tick after a resume) the frames of the robots
  // that have not answered. That first tick waits up to half of
  // --peer-timeout-s (if longer than the tick timeout) for the robots that
  // are waited for: in the undisturbed match a live robot answers, and its
  // answer may be late here for reasons of the restart alone (discovery; a
  // dead world's reader that the robot's writer still serves until its
  // 10 s lease ends, common/dds TopicWriter::write), which must not make it
  // miss the tick. The referee, which waits --peer-timeout-s from the
  // WorldTruth(t) it answered to the next, is not given up on by then.
  void collect_commands(int64_t t, bool resend_frames, TickInputs* inputs) {
    const bool patient = resend_frames || Clock::now() < patient_until_;
    const int wait_ms = patient ? std::max(o_.tick_timeout_ms, 1000 * o_.peer_timeout_s / 2) : o_.tick_timeout_ms;
    const auto deadline = Clock::now() + milliseconds(wait_ms);
    auto resend_at = Clock::now() + kResendPeriod;
    std::unique_lock<std::mutex> lock(mu_);
    while (true) {
      const bool any_hello = std::find(hello_again_.begin(), hello_again_.end(), true) != hello_again_.end();
      if (have_present_ >= present_ || end_ready_locked() || dds::shutdown_requested()) break;
      const auto now = Clock::now();
      if (now >= deadline) break;
      if (any_hello || now >= resend_at) {
        std::array<bool, kMaxRobots> again = hello_again_;
        hello_again_ = {};
        const bool periodic = now >= resend_at;
        if (periodic) {
          resend_at = now + kResendPeriod;
          for (int id = 0; id < o_.robots; ++id) again[id] = again[id] || (resend_frames && !got_[id]);
        }
        const bool truth_again = periodic && !controls_ready_locked(t);
        lock.unlock();
        for (int id = 0; id < o_.robots; ++id) {
          if (again[id]) publish_frame(id);
        }
        if (truth_again) publish_truth();
        lock.lock();
        continue;
      }
      cv_.wait_until(lock, std::min(deadline, resend_at), [&] {
        return have_present_ >= present_ || end_ready_locked() || dds::shutdown_requested() ||
               std::find(hello_again_.begin(), hello_again_.end(), true) != hello_again_.end();
      });
    }
    collecting_ = false;
    // The referee has ended the match: robots that stopped at the final
    // whistle are not missing.
    if (end_ready_locked()) return;
    const Presence before = state_.presence;
    state_.presence = next_presence(before, got_, o_.robots);
    for (int id = 0; id < o_.robots; ++id) {
      if (got_[id]) inputs->commands[id] = wire_[id];
      if (!got_[id] && !before.absent[id]) {
        std::fprintf(stderr, "worldsim: tick %lld: no command from %s within %d ms; it stands still\n",
                     static_cast<long long>(t), RobotId::from_wire(id)->name().c_str(), wait_ms);
      }
      if (state_.presence.absent[id] != before.absent[id]) {
        std::fprintf(stderr, "worldsim: tick %lld: %s is %s\n", static_cast<long long>(t),
                     RobotId::from_wire(id)->name().c_str(),
                     state_.presence.absent[id] ? "absent: not waited for until it answers again"
                                                : "answering again");
      }
    }
  }

  const WorldNodeOptions& o_;
  const MatchHeader header_;
  World world_;
  SensorFrameRenderer renderer_;  // blobs or image, per robot
  Endpoints ep_;
  std::unique_ptr<WorldJournalWriter> journal_;  // --journal
  LoopState state_;                               // main thread only
  msg::WorldTruth truth_;                         // of the current tick
  Clock::time_point truth_at_{};                  // when truth_ was last published
  std::array<msg::SensorFrame, kMaxRobots> frames_;  // each robot's frame of the current tick
  Clock::time_point journaled_at_{};
  TickTiming timing_;
  // Shared with the DDS threads (on_commands, on_controls), under mu_.
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<uint32_t, msg::WorldControl> pending_;
  uint32_t taken_seq_ = 0;  // highest control seq moved out of pending_
  int64_t collecting_tick_ = -2;
  bool collecting_ = false;
  std::array<bool, kMaxRobots> got_{};
  std::array<WireCommand, kMaxRobots> wire_{};
  std::array<bool, kMaxRobots> waited_{};  // this tick waits for the robot
  // An absent robot's command for the last tick came after its wait closed:
  // it is alive, and the next tick waits for it (else a robot whose frame
  // goes out last could lose the race to the others' answers every tick).
  std::array<bool, kMaxRobots> late_{};
  int present_ = 0;       // robots waited for this tick
  int have_present_ = 0;  // of them, answered
  std::array<bool, kMaxRobots> hello_{};        // said hello (the start handshake)
  std::array<bool, kMaxRobots> hello_again_{};  // said hello mid-match: send its frame again
  // After a resume, until then, robots are waited for as in the first tick
  // (kPatienceAfterResume).
  Clock::time_point patient_until_{};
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
  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, "legged worldsim",
                                     dds::participant_id_for(dds::kWorldParticipantSlot, o.incarnation));
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  WorldLoop loop(o, def, *camera, match_header(o));
  return loop.run(**ctx);
}

}  // namespace legged::worldsim
