#include "referee/app/referee_node.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/core/hash.h"
#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/shutdown.h"
#include "common/dds/topics.h"
#include "common/field/field_model.h"
#include "gamePubSubTypes.h"
#include "referee/app/match_record.h"
#include "referee/rules/referee_core.h"
#include "refereePubSubTypes.h"
#include "worldPubSubTypes.h"

namespace legged::referee {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

TruthView to_truth_view(const msg::WorldTruth& m, bool* valid) {
  TruthView v;
  v.tick = m.tick();
  v.ball_m = {m.ball_x_m(), m.ball_y_m()};
  *valid = std::isfinite(m.ball_x_m()) && std::isfinite(m.ball_y_m());
  if (m.ball_in_goal() == msg::GOAL_YELLOW) v.ball_in_goal = GoalColour::kYellow;
  if (m.ball_in_goal() == msg::GOAL_BLUE) v.ball_in_goal = GoalColour::kBlue;
  for (const auto& r : m.robots()) {
    if (r.robot_id() >= kMaxRobots) {
      *valid = false;
      continue;
    }
    auto& rv = v.robots[r.robot_id()];
    rv.pose = {r.pose().x_m(), r.pose().y_m(), r.pose().heading_rad()};
    rv.active = r.active();
    rv.answered = r.answered();
  }
  v.state_hash = m.state_hash();
  return v;
}

void to_control_msg(const ControlRequest& c, uint32_t seq, int64_t tick, msg::WorldControl* m) {
  m->game_revision(0);
  m->seq(seq);
  m->tick(static_cast<int32_t>(tick));
  switch (c.kind) {
    case ControlKind::kPlaceRobot: m->type(msg::CONTROL_PLACE_ROBOT); break;
    case ControlKind::kPlaceBall: m->type(msg::CONTROL_PLACE_BALL); break;
    case ControlKind::kPause: m->type(msg::CONTROL_PAUSE); break;
    case ControlKind::kResume: m->type(msg::CONTROL_RESUME); break;
    case ControlKind::kSetActive: m->type(msg::CONTROL_SET_ACTIVE); break;
    case ControlKind::kEnd: m->type(msg::CONTROL_END); break;
  }
  m->robot_id(static_cast<uint16_t>(c.robot_wire_id));
  m->pose().x_m(c.pose.x_m);
  m->pose().y_m(c.pose.y_m);
  m->pose().heading_rad(c.pose.heading_rad);
  m->active(c.active);
}

void to_event_msg(const GameEvent& e, msg::RefereeEvent* m) {
  m->command_id("");
  m->tick(static_cast<int32_t>(e.tick));
  m->type(e.type.substr(0, 32));
  m->accepted(true);
  m->detail(e.detail.substr(0, 256));
  m->robot_ids().clear();
  for (int r : e.robots) {
    if (m->robot_ids().size() < 6) m->robot_ids().push_back(static_cast<uint16_t>(r));
  }
}

void to_answer_msg(const OrderAnswer& a, msg::RefereeEvent* m) {
  m->command_id(a.command_id.substr(0, 64));
  m->tick(static_cast<int32_t>(a.tick));
  m->type(a.applied ? "applied" : "rejected");
  m->accepted(a.applied);
  m->detail(a.detail.substr(0, 256));
  m->robot_ids().clear();
  for (int r : a.robots) {
    if (m->robot_ids().size() < 6) m->robot_ids().push_back(static_cast<uint16_t>(r));
  }
}

RefereeOrder to_order(const msg::RefereeCommand& c) {
  RefereeOrder o;
  o.command_id = c.command_id();
  o.verb = c.verb();
  o.args.assign(c.args().begin(), c.args().end());
  o.reason = c.reason();
  return o;
}

// Publishes WorldControls with consecutive sequence numbers and the
// GameState when it changes (ignoring the clock) or a simulated second
// after the last one, each with the next revision.
class GameStatePublisher {
 public:
  using GameWriter = dds::TopicWriter<msg::GameState, msg::GameStatePubSubType>;
  using ControlWriter = dds::TopicWriter<msg::WorldControl, msg::WorldControlPubSubType>;
  static constexpr int64_t kClockRefreshTicks = 25;

  GameStatePublisher(GameWriter& game, ControlWriter& control) : game_(game), control_(control) {}

  bool control(const ControlRequest& c, int64_t tick) {
    msg::WorldControl m;
    to_control_msg(c, ++seq_, tick, &m);
    return control_.write(m);
  }
  bool tick_done(int64_t tick) {
    msg::WorldControl m;
    m.seq(++seq_);
    m.tick(static_cast<int32_t>(tick));
    m.type(msg::CONTROL_TICK_DONE);
    m.game_revision(revision_);
    return control_.write(m);
  }
  void maybe_publish_state(const GameState& g, int64_t tick) {
    if (tick - last_published_tick_ >= kClockRefreshTicks || !same_except_clock(g, last_)) publish_state(g, tick);
  }
  bool publish_state(GameState g, int64_t tick) {
    g.revision = ++revision_;
    g.tick = tick;
    g.last_control_seq = seq_;
    last_ = g;
    last_published_tick_ = tick;
    to_msg(g, &msg_);
    return game_.write(msg_);
  }

 private:
  static bool same_except_clock(const GameState& a, const GameState& b) {
    if (a.state != b.state || a.half != b.half || a.kickoff_team != b.kickoff_team || a.paused != b.paused) {
      return false;
    }
    for (int i = 0; i < 2; ++i) {
      const TeamGameState &x = a.teams[i], &y = b.teams[i];
      if (x.score != y.score || x.attacks_yellow != y.attacks_yellow || x.penalized != y.penalized ||
          x.active != y.active || x.name != y.name) {
        return false;
      }
    }
    return true;
  }

  GameWriter& game_;
  ControlWriter& control_;
  uint32_t seq_ = 0;
  uint32_t revision_ = 0;
  int64_t last_published_tick_ = -1;
  GameState last_;
  msg::GameState msg_;
};

}  // namespace

int run_referee_node(const RefereeNodeOptions& o) {
  dds::install_shutdown_handlers();
  if (o.half_s != -1.0 && !(o.half_s > 0.0)) return cli::fail("--half: must be a positive number of seconds");
  for (const std::string* team : {&o.home, &o.away}) {
    if (auto p = team_config_path(o.config_dir, *team); !p) return cli::fail(p.status());
  }
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return cli::fail(field.status());
  auto rules = RulesDef::load(o.rules_path);
  if (!rules) return cli::fail(rules.status());
  if (o.half_s > 0) rules->half_s = o.half_s;
  if (o.manual) rules->auto_start = false;

  MatchRecord record(o, *rules);
  if (Status s = record.open_log(); !s.ok()) return cli::fail(s);

  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, "legged referee");
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  dds::TopicWriter<msg::GameState, msg::GameStatePubSubType> game_writer;
  dds::TopicWriter<msg::WorldControl, msg::WorldControlPubSubType> control_writer;
  dds::TopicWriter<msg::RefereeEvent, msg::RefereeEventPubSubType> event_writer;
  dds::TopicReader<msg::WorldTruth, dds::Bounded<msg::WorldTruthPubSubType>> truth_reader;
  dds::TopicReader<msg::RefereeCommand, msg::RefereeCommandPubSubType> command_reader;
  for (Status s : {command_reader.init(**ctx, dds::kRefereeCommand.name, dds::kRefereeCommand.reader_profile),
                   game_writer.init(**ctx, dds::kGameState.name, dds::kGameState.writer_profile),
                   control_writer.init(**ctx, dds::kWorldControl.name, dds::kWorldControl.writer_profile),
                   event_writer.init(**ctx, dds::kRefereeEvent.name, dds::kRefereeEvent.writer_profile),
                   truth_reader.init(**ctx, dds::kWorldTruth.name, dds::kWorldTruth.reader_profile)}) {
    if (!s.ok()) return cli::fail(s, cli::kExitFailed);
  }

  RefereeCore core(*rules, *field, o.home, o.away);
  GameStatePublisher publisher(game_writer, control_writer);
  // The referee's hello: the first GameState (transient local) and a
  // TICK_DONE for tick -1, which the world waits for before tick 0 — sent
  // in answer to the world's start probe (a WorldTruth for tick -1), which
  // proves the truth path carries samples, so WorldTruth(0) is not lost.
  const auto hello_deadline = Clock::now() + std::chrono::seconds(o.start_timeout_s);
  bool probed = false;
  while (!probed && !dds::shutdown_requested()) {
    truth_reader.take_all([&](const msg::WorldTruth& m) { probed = probed || m.tick() == -1; });
    if (probed) break;
    if (Clock::now() >= hello_deadline) {
      return cli::fail("referee: no worldsim appeared on domain " + std::to_string(o.domain_id) + " within " +
                           std::to_string(o.start_timeout_s) + " s",
                       cli::kExitFailed);
    }
    truth_reader.wait(milliseconds(20));
  }
  if (!publisher.publish_state(core.state(), -1) || !publisher.tick_done(-1)) {
    return cli::fail("referee: cannot publish GameState", cli::kExitFailed);
  }

  int64_t expected_tick = 0;
  auto last_truth = Clock::now();
  bool started = false;
  // Commands wait here for the next tick's step: what a step applies
  // depends only on what arrived before it, never on the wall clock.
  std::vector<RefereeOrder> orders;
  while (!dds::shutdown_requested()) {
    bool progressed = false;
    std::string bad;
    command_reader.take_all([&](const msg::RefereeCommand& c) { orders.push_back(to_order(c)); });
    truth_reader.take_all([&](const msg::WorldTruth& m) {
      if (core.finished() || !bad.empty()) return;
      if (m.tick() != expected_tick) {
        if (m.tick() > expected_tick) bad = "WorldTruth jumped from tick " + std::to_string(expected_tick) +
                                            " to " + std::to_string(m.tick());
        return;  // a stale repeat is ignored
      }
      bool valid = true;
      const TruthView truth = to_truth_view(m, &valid);
      if (!valid) {
        bad = "WorldTruth at tick " + std::to_string(m.tick()) + " is malformed";
        return;
      }
      RefereeStep step = core.step(truth, orders);
      orders.clear();
      for (const ControlRequest& c : step.controls) publisher.control(c, truth.tick);
      publisher.maybe_publish_state(step.state, truth.tick);
      publisher.tick_done(truth.tick);
      for (const GameEvent& e : step.events) {
        msg::RefereeEvent em;
        to_event_msg(e, &em);
        event_writer.write(em);
      }
      for (const OrderAnswer& a : step.answers) {
        msg::RefereeEvent em;
        to_answer_msg(a, &em);
        event_writer.write(em);
      }
      record.on_tick(m, step);
      ++expected_tick;
      progressed = true;
    });
    if (!bad.empty()) return cli::fail("referee: " + bad, cli::kExitFailed);
    if (core.finished()) break;
    if (progressed) {
      last_truth = Clock::now();
      started = true;
    } else {
      const auto limit = started ? milliseconds(o.truth_timeout_ms) : std::chrono::seconds(o.start_timeout_s);
      if (Clock::now() - last_truth > limit) {
        return cli::fail("referee: no WorldTruth for tick " + std::to_string(expected_tick) + " (is worldsim running?)",
                         cli::kExitFailed);
      }
      truth_reader.wait(milliseconds(50));
    }
  }
  const bool finished = core.finished();
  if (Status s = record.write_result(core, finished); !s.ok()) return cli::fail(s, cli::kExitFailed);
  const GameState& g = core.state();
  std::fprintf(stderr, "referee: %s %s %d - %d %s\n", finished ? "final" : "stopped", g.teams[0].name.c_str(),
               g.teams[0].score, g.teams[1].score, g.teams[1].name.c_str());
  // Let the last GameState and WorldControl reach every reader before the
  // participant goes away.
  std::this_thread::sleep_for(milliseconds(200));
  return finished || dds::shutdown_requested() ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace legged::referee
