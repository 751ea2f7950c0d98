#include "referee/app/referee_node.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/dds/topics.h"
#include "common/field/field_model.h"
#include "common/journal/journal.h"
#include "gamePubSubTypes.h"
#include "referee/app/game_state_publisher.h"
#include "referee/app/match_record.h"
#include "referee/app/referee_journal.h"
#include "referee/app/referee_msg.h"
#include "referee/app/referee_tick.h"
#include "referee/app/robot_status_feed.h"
#include "referee/app/tick_gate.h"
#include "referee/rules/referee_core.h"
#include "refereePubSubTypes.h"
#include "worldPubSubTypes.h"

namespace legged::referee {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Endpoints {
  dds::TopicWriter<msg::GameState, msg::GameStatePubSubType> game;
  dds::TopicWriter<msg::WorldControl, msg::WorldControlPubSubType> control;
  dds::TopicWriter<msg::RefereeEvent, msg::RefereeEventPubSubType> event;
  dds::TopicReader<msg::WorldTruth, dds::Bounded<msg::WorldTruthPubSubType>> truth;
  dds::TopicReader<msg::RefereeCommand, msg::RefereeCommandPubSubType> command;

  Status init(dds::DdsContext& ctx) {
    for (Status s : {command.init(ctx, dds::kRefereeCommand.name, dds::kRefereeCommand.reader_profile),
                     game.init(ctx, dds::kGameState.name, dds::kGameState.writer_profile),
                     control.init(ctx, dds::kWorldControl.name, dds::kWorldControl.writer_profile),
                     event.init(ctx, dds::kRefereeEvent.name, dds::kRefereeEvent.writer_profile),
                     truth.init(ctx, dds::kWorldTruth.name, dds::kWorldTruth.reader_profile)}) {
      if (!s.ok()) return s;
    }
    return Status::Ok();
  }
};

// The referee's decisions onto its DDS writers.
class DdsDecisionSink : public DecisionSink {
 public:
  explicit DdsDecisionSink(Endpoints& ep) : ep_(ep) {}
  bool write(const msg::GameState& m) override { return ep_.game.write(m); }
  bool write(const msg::WorldControl& m) override { return ep_.control.write(m); }

 private:
  Endpoints& ep_;
};

// The referee's loop: one decision per WorldTruth, in tick order.
class RefereeLoop {
 public:
  // `statuses`: the robots' beliefs for the log; null when not logging.
  RefereeLoop(const RefereeNodeOptions& o, const RulesDef& rules, const FieldModel& field, Endpoints& ep,
              MatchRecord& record, RobotStatusFeed* statuses)
      : o_(o), ep_(ep), sink_(ep), tick_(rules, field, o.home, o.away, sink_, record), core_(tick_.core()),
        publisher_(tick_.publisher()), record_(record), statuses_(statuses) {}

  // Rebuilds the state from the journal's tick records (nothing is
  // published), leaving the journal open for appending. Returns the number
  // of ticks replayed.
  Expected<int64_t> resume(const journal::Contents& contents, const JournalHeader& want) {
    if (contents.records.empty() || contents.records[0].type != static_cast<uint8_t>(JournalRecordType::kHeader)) {
      return Status::Error("--resume: " + o_.journal_path + ": the journal has no header record");
    }
    auto header = decode_header(contents.records[0].payload);
    if (!header) return Status::Error("--resume: " + o_.journal_path + ": " + header.status().message());
    if (!(*header == want)) {
      return Status::Error("--resume: " + o_.journal_path + " is the journal of another match (" +
                           header->difference_from(want) + ")");
    }
    replaying_ = true;
    publisher_.set_live(false);
    hello_sent_ = true;
    tick_.start();
    for (size_t i = 1; i < contents.records.size(); ++i) {
      const journal::Record& rec = contents.records[i];
      if (rec.type != static_cast<uint8_t>(JournalRecordType::kTick)) continue;
      auto tick = decode_tick(rec.payload);
      if (!tick) return Status::Error("--resume: " + o_.journal_path + ": record " + std::to_string(i) + ": " +
                                      tick.status().message());
      if (tick->truth.tick() != expected_tick_) {
        return Status::Error("--resume: " + o_.journal_path + ": record " + std::to_string(i) + " is tick " +
                             std::to_string(tick->truth.tick()) + ", expected " + std::to_string(expected_tick_));
      }
      bool valid = true;
      const TruthView truth = to_truth_view(tick->truth, &valid);
      if (!valid) return Status::Error("--resume: " + o_.journal_path + ": record " + std::to_string(i) + " is malformed");
      if (Status s = decide(tick->truth, truth, tick->orders); !s.ok()) return s;
    }
    replaying_ = false;
    publisher_.set_live(true);
    auto writer = journal::Writer::open_for_append(o_.journal_path, contents);
    if (!writer) return writer.status();
    journal_ = std::move(*writer);
    return expected_tick_;
  }

  Status start_journal(const JournalHeader& header) {
    auto writer = journal::Writer::create(o_.journal_path);
    if (!writer) return writer.status();
    journal_ = std::move(*writer);
    journal_->append(static_cast<uint8_t>(JournalRecordType::kHeader), encode_header(header));
    return journal_->flush();
  }

  int run() {
    if (!hello_sent_) {
      if (int code = hello(); code >= 0) return code;
    } else {
      // A resumed referee: the world and the robots are waiting mid-match.
      // Whatever of the last decided tick they may have missed goes out
      // again; they drop what they already hold.
      if (!publisher_.republish_recent_states() || !publisher_.republish_last_tick()) {
        return cli::fail("referee: cannot publish GameState", cli::kExitFailed);
      }
      std::fprintf(stderr, "referee: resumed at tick %lld on domain %d\n", static_cast<long long>(expected_tick_),
                   o_.domain_id);
    }
    auto last_truth = Clock::now();
    bool started = expected_tick_ > 0;
    while (!dds::shutdown_requested()) {
      bool progressed = false;
      std::string bad;
      ep_.command.take_all([&](const msg::RefereeCommand& c) {
        if (!gate_.take(c, expected_tick_ - 1)) orders_.push_back(to_order(c));
      });
      for (const msg::RefereeEvent& e : gate_.pending()) ep_.event.write(e);
      std::vector<msg::WorldTruth> truths = ep_.truth.take_samples();
      if (early_truth_) {
        truths.insert(truths.begin(), *early_truth_);
        early_truth_.reset();
      }
      for (const msg::WorldTruth& m : truths) {
        if (core_.finished() || !bad.empty()) break;
        if (m.tick() == expected_tick_ - 1 && expected_tick_ > 0) {
          // A restarted world asks again for the tick decided last.
          publisher_.republish_last_tick();
          continue;
        }
        if (m.tick() != expected_tick_) {
          if (m.tick() > expected_tick_) {
            bad = "WorldTruth jumped from tick " + std::to_string(expected_tick_) + " to " + std::to_string(m.tick());
          }
          continue;  // a stale repeat is ignored
        }
        if (!gate_.may_decide(m.tick())) {
          early_truth_ = m;  // kept until its gate comes
          break;
        }
        bool valid = true;
        const TruthView truth = to_truth_view(m, &valid);
        if (!valid) {
          bad = "WorldTruth at tick " + std::to_string(m.tick()) + " is malformed";
          break;
        }
        if (Status s = decide(m, truth, std::move(orders_)); !s.ok()) return cli::fail(s, cli::kExitFailed);
        orders_.clear();
        for (const msg::RefereeEvent& e : gate_.after(m.tick())) ep_.event.write(e);
        progressed = true;
      }
      if (!bad.empty()) return cli::fail("referee: " + bad, cli::kExitFailed);
      if (core_.finished()) break;
      if (progressed) {
        last_truth = Clock::now();
        started = true;
      } else {
        const auto limit = started ? std::chrono::seconds(o_.peer_timeout_s) : std::chrono::seconds(o_.start_timeout_s);
        if (Clock::now() - last_truth > limit) {
          return cli::fail("referee: no WorldTruth for tick " + std::to_string(expected_tick_) + " within " +
                               std::to_string(limit.count()) + " s (is worldsim running?)",
                           cli::kExitFailed);
        }
        if (gate_.holding(expected_tick_)) {
          ep_.command.wait(milliseconds(50));
        } else {
          ep_.truth.wait(milliseconds(50));
        }
      }
    }
    const bool finished = core_.finished();
    if (journal_) journal_->flush();
    if (Status s = record_.write_result(core_, finished); !s.ok()) return cli::fail(s, cli::kExitFailed);
    if (Status s = record_.close_log(); !s.ok()) return cli::fail(s, cli::kExitFailed);
    const GameState& g = core_.state();
    std::fprintf(stderr, "referee: %s %s %d - %d %s\n", finished ? "final" : "stopped", g.teams[0].name.c_str(),
                 g.teams[0].score, g.teams[1].score, g.teams[1].name.c_str());
    // Let the last GameState and WorldControl reach every reader before the
    // participant goes away.
    std::this_thread::sleep_for(milliseconds(200));
    return finished || dds::shutdown_requested() ? cli::kExitOk : cli::kExitFailed;
  }

 private:
  // The referee's hello: the first GameState (transient local) and a
  // TICK_DONE for tick -1, which the world waits for before tick 0 — sent
  // in answer to the world's start probe (a WorldTruth for tick -1), which
  // proves the truth path carries samples, so WorldTruth(0) is not lost. A
  // referee restarted before it decided any tick may find the world past
  // its probes, asking for tick 0: that truth is kept for the loop.
  // Returns an exit code to stop with, or -1 to go on.
  int hello() {
    const auto hello_deadline = Clock::now() + std::chrono::seconds(o_.start_timeout_s);
    bool probed = false;
    while (!probed && !dds::shutdown_requested()) {
      ep_.truth.take_all([&](const msg::WorldTruth& m) {
        probed = probed || m.tick() == -1;
        if (m.tick() == 0 && o_.resume) {
          probed = true;
          early_truth_ = m;
        }
      });
      if (probed) break;
      if (Clock::now() >= hello_deadline) {
        return cli::fail("referee: no worldsim appeared on domain " + std::to_string(o_.domain_id) + " within " +
                             std::to_string(o_.start_timeout_s) + " s",
                         cli::kExitFailed);
      }
      ep_.truth.wait(milliseconds(20));
    }
    if (dds::shutdown_requested()) return cli::kExitOk;
    hello_sent_ = true;
    if (!tick_.start()) {
      return cli::fail("referee: cannot publish GameState", cli::kExitFailed);
    }
    return -1;
  }

  // Decides tick m.tick() with `orders`: journals it (write-ahead), then
  // publishes its controls, GameState, TICK_DONE and events (nothing while
  // replaying), and records it.
  Status decide(const msg::WorldTruth& m, const TruthView& truth, std::vector<RefereeOrder> orders) {
    RefereeStep step = tick_.rule(truth, orders);
    if (journal_ && !replaying_) {
      journal_->append(static_cast<uint8_t>(JournalRecordType::kTick), encode_tick(m, orders));
      if (Status s = journal_->flush(); !s.ok()) return s;
    }
    if (statuses_ && !replaying_) statuses_->drain_into(record_);
    const bool ok = tick_.publish(m, truth, step);
    if (!ok) std::fprintf(stderr, "referee: tick %lld: a control or GameState was refused by DDS\n",
                          static_cast<long long>(truth.tick));
    if (!replaying_) {
      for (const GameEvent& e : step.events) {
        msg::RefereeEvent em;
        to_event_msg(e, &em);
        ep_.event.write(em);
      }
      for (const OrderAnswer& a : step.answers) {
        msg::RefereeEvent em;
        to_answer_msg(a, &em);
        ep_.event.write(em);
      }
    }
    ++expected_tick_;
    if (!replaying_ && o_.on_decided) o_.on_decided(truth.tick, core_.state());
    return Status::Ok();
  }

  const RefereeNodeOptions& o_;
  Endpoints& ep_;
  DdsDecisionSink sink_;
  RefereeTick tick_;
  RefereeCore& core_;
  GameStatePublisher& publisher_;
  MatchRecord& record_;
  RobotStatusFeed* statuses_;
  std::unique_ptr<journal::Writer> journal_;
  int64_t expected_tick_ = 0;
  bool hello_sent_ = false;
  bool replaying_ = false;  // resume() is running the journal through decide()
  std::vector<RefereeOrder> orders_;  // arrived since the last step; applied at the next
  std::optional<msg::WorldTruth> early_truth_;
  TickGate gate_{o_.gated};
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
  if (o.resume && o.journal_path.empty()) return cli::fail("--resume: needs --journal FILE");

  const JournalHeader header{o.home, o.away, rules->half_s, o.seed, o.camera_mode, o.manual, read_text(o.rules_path)};
  std::optional<journal::Contents> contents;
  if (o.resume) {
    if (std::filesystem::exists(o.journal_path)) {
      auto c = journal::read(o.journal_path);
      if (!c) return cli::fail("--resume: " + c.status().message());
      contents = std::move(*c);
      // Died before its header reached the file: nothing was decided.
      if (contents->records.empty()) contents.reset();
    } else {
      std::fprintf(stderr, "referee: --resume: no journal at %s yet; starting from the beginning\n",
                   o.journal_path.c_str());
    }
  }

  MatchRecord record({o.home, o.away, o.seed, o.camera_mode, o.result_path, o.log_path}, *rules);
  if (Status s = record.open_log(); !s.ok()) return cli::fail(s);
  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, "legged referee",
                                     dds::participant_id_for(dds::kRefereeParticipantSlot, o.incarnation));
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  Endpoints ep;
  if (Status s = ep.init(**ctx); !s.ok()) return cli::fail(s, cli::kExitFailed);

  // The log's robot beliefs: subscribed to only when the referee logs.
  std::unique_ptr<RobotStatusFeed> statuses;
  if (!o.log_path.empty()) {
    statuses = std::make_unique<RobotStatusFeed>();
    if (Status s = statuses->init(**ctx); !s.ok()) return cli::fail(s, cli::kExitFailed);
  }
  RefereeLoop loop(o, *rules, *field, ep, record, statuses.get());
  if (contents) {
    const auto t0 = Clock::now();
    auto replayed = loop.resume(*contents, header);
    if (!replayed) return cli::fail(replayed.status());
    std::fprintf(stderr, "referee: rebuilt %lld ticks from %s in %.3f s%s\n", static_cast<long long>(*replayed),
                 o.journal_path.c_str(), std::chrono::duration<double>(Clock::now() - t0).count(),
                 contents->torn_tail ? " (a torn last record was dropped)" : "");
  } else if (!o.journal_path.empty()) {
    if (Status s = loop.start_journal(header); !s.ok()) return cli::fail(s, cli::kExitFailed);
  }
  return loop.run();
}

}  // namespace legged::referee
