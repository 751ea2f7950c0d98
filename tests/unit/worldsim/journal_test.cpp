// The world's journal (worldsim/journal/): a tick record round-trips bit
// for bit; replaying the journal of an in-process match (legs on, PWalk
// leg frames, robots that miss ticks, refused commands, every kind of
// control) rebuilds a World whose state equals the live one at every tick;
// a torn tail is cut and the journal goes on; a journal of another match
// is refused; the presence bookkeeping makes a robot absent after one miss.
#include "worldsim/journal/world_journal.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <vector>

#include "common/core/hash.h"
#include "common/core/rng.h"
#include "robot/motion/pwalk/pwalk.h"

namespace legged::worldsim {
namespace {

namespace pw = legged::robot::pwalk;

uint32_t bits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Field by field, floats by their bit patterns (NaN payloads, -0).
void expect_same(const WireCommand& a, const WireCommand& b) {
  for (int k = 0; k < kSubstepsPerTick; ++k) {
    for (int j = 0; j < 12; ++j) EXPECT_EQ(bits(a.leg_rad[k][j]), bits(b.leg_rad[k][j])) << k << "," << j;
  }
  EXPECT_EQ(a.walk_type, b.walk_type);
  for (auto [x, y] : {std::pair{a.forward_m_per_step, b.forward_m_per_step}, {a.left_m_per_step, b.left_m_per_step},
                      {a.turn_ccw_rad_per_step, b.turn_ccw_rad_per_step}, {a.step_period_s, b.step_period_s},
                      {a.head_tilt_rad, b.head_tilt_rad}, {a.head_pan_rad, b.head_pan_rad},
                      {a.mouth_rad, b.mouth_rad}}) {
    EXPECT_EQ(bits(x), bits(y));
  }
}

void expect_same(const TickInputs& a, const TickInputs& b) {
  EXPECT_EQ(a.tick, b.tick);
  for (int id = 0; id < kMaxRobots; ++id) {
    ASSERT_EQ(a.commands[id].has_value(), b.commands[id].has_value()) << id;
    if (a.commands[id]) expect_same(*a.commands[id], *b.commands[id]);
  }
  ASSERT_EQ(a.controls.size(), b.controls.size());
  for (size_t i = 0; i < a.controls.size(); ++i) {
    const ControlInput &x = a.controls[i], &y = b.controls[i];
    EXPECT_EQ(x.seq, y.seq);
    EXPECT_EQ(x.tick, y.tick);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.robot_id, y.robot_id);
    EXPECT_EQ(bits(x.x_m), bits(y.x_m));
    EXPECT_EQ(bits(x.y_m), bits(y.y_m));
    EXPECT_EQ(bits(x.heading_rad), bits(y.heading_rad));
    EXPECT_EQ(x.active, y.active);
    EXPECT_EQ(x.game_revision, y.game_revision);
  }
  EXPECT_EQ(a.presence.answered, b.presence.answered);
  EXPECT_EQ(a.presence.absent, b.presence.absent);
  EXPECT_EQ(a.presence.misses, b.presence.misses);
}

float random_float(RngStream& rng) {
  switch (rng.below(8)) {
    case 0: return 0.0f;
    case 1: return -0.0f;
    case 2: return std::numeric_limits<float>::quiet_NaN();
    case 3: return -std::numeric_limits<float>::infinity();
    case 4: return std::numeric_limits<float>::denorm_min();
    case 5: {
      float f;
      const uint32_t b = static_cast<uint32_t>(rng.next_u64());  // any pattern, NaN payloads included
      std::memcpy(&f, &b, sizeof f);
      return f;
    }
    default: return static_cast<float>(rng.uniform(-3.0, 3.0));
  }
}

TickInputs random_inputs(RngStream& rng, int64_t tick) {
  TickInputs in;
  in.tick = tick;
  for (int id = 0; id < kMaxRobots; ++id) {
    if (rng.bernoulli(0.2)) continue;
    WireCommand c;
    for (auto& frame : c.leg_rad) {
      for (float& v : frame) v = random_float(rng);
    }
    c.walk_type = static_cast<uint8_t>(rng.below(256));
    for (float* v : {&c.forward_m_per_step, &c.left_m_per_step, &c.turn_ccw_rad_per_step, &c.step_period_s,
                     &c.head_tilt_rad, &c.head_pan_rad, &c.mouth_rad}) {
      *v = random_float(rng);
    }
    in.commands[id] = c;
  }
  const int controls = static_cast<int>(rng.below(5));
  for (int i = 0; i < controls; ++i) {
    ControlInput c;
    c.seq = static_cast<uint32_t>(rng.next_u64());
    c.tick = static_cast<int32_t>(rng.next_u64());
    c.kind = static_cast<ControlKind>(rng.below(7));
    c.robot_id = static_cast<uint16_t>(rng.below(70000));
    c.x_m = rng.normal();
    c.y_m = -0.0;
    c.heading_rad = std::numeric_limits<double>::quiet_NaN();
    c.active = rng.bernoulli(0.5);
    c.game_revision = static_cast<uint32_t>(rng.next_u64());
    in.controls.push_back(c);
  }
  for (int id = 0; id < kMaxRobots; ++id) {
    in.presence.answered[id] = rng.bernoulli(0.5);
    in.presence.absent[id] = rng.bernoulli(0.5);
    in.presence.misses[id] = rng.bernoulli(0.5) ? 0 : static_cast<uint32_t>(rng.next_u64());
  }
  return in;
}

TEST(WorldJournal, TickRecordsRoundTripBitForBit) {
  RngStream rng(7, 1);
  CommandCodec writer, reader;
  for (int64_t t = -1; t < 500; ++t) {
    const TickInputs in = random_inputs(rng, t);
    const std::string payload = encode_tick(in, &writer);
    TickInputs out;
    ASSERT_TRUE(decode_tick(payload, &reader, &out).ok()) << t;
    expect_same(in, out);
  }
}

TEST(WorldJournal, HeaderRoundTripsAndACutRecordIsRefused) {
  MatchHeader h;
  h.seed = 42;
  h.camera_mode = "blobs";
  h.legs = false;
  h.robots = 4;
  h.image_camera.lighting = 0.7;
  h.image_camera.light_warmth = -0.15;
  h.config_hash = 0x1234;
  auto back = decode_header(encode_header(h));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(header_mismatch(*back, h), "");
  EXPECT_EQ(back->image_camera.light_warmth, -0.15);
  EXPECT_FALSE(decode_header(encode_header(h).substr(0, 20)).ok());

  RngStream rng(3, 1);
  CommandCodec writer;
  const std::string payload = encode_tick(random_inputs(rng, 5), &writer);
  for (size_t cut = 0; cut < payload.size(); cut += 7) {
    CommandCodec reader;
    TickInputs out;
    EXPECT_FALSE(decode_tick(payload.substr(0, cut), &reader, &out).ok()) << cut;
  }
}

TEST(WorldJournal, AHeaderOfAnotherMatchIsNamed) {
  MatchHeader a;
  MatchHeader b = a;
  b.seed = 4;
  EXPECT_NE(header_mismatch(a, b).find("seed 1 in the journal, 4 here"), std::string::npos);
  b = a;
  b.camera_mode = "blobs";
  EXPECT_NE(header_mismatch(a, b).find("--camera image in the journal, blobs here"), std::string::npos);
  b = a;
  b.image_camera.noise_sigma = 3.0;
  EXPECT_NE(header_mismatch(a, b).find("--image-noise"), std::string::npos);
  b = a;
  b.image_camera.light_warmth = 0.1;
  EXPECT_NE(header_mismatch(a, b).find("camera light_warmth"), std::string::npos);
  b = a;
  b.config_hash = 99;
  EXPECT_NE(header_mismatch(a, b).find("field.yaml/robot.yaml"), std::string::npos);
}

TEST(WorldJournal, ARobotIsAbsentAfterOneMissAndBackWithItsFirstAnswer) {
  Presence p;
  std::array<bool, kMaxRobots> got{{true, false, true, true, true, true}};
  p = next_presence(p, got, 5);
  EXPECT_FALSE(p.answered[1]);
  EXPECT_TRUE(p.absent[1]);
  EXPECT_EQ(p.misses[1], 1u);
  EXPECT_FALSE(p.answered[5]);  // beyond --robots
  EXPECT_FALSE(p.absent[5]);
  p = next_presence(p, got, 5);
  EXPECT_EQ(p.misses[1], 2u);
  got[1] = true;
  p = next_presence(p, got, 5);
  EXPECT_TRUE(p.answered[1]);
  EXPECT_FALSE(p.absent[1]);
  EXPECT_EQ(p.misses[1], 0u);
}

// A fuller state hash than World::state_hash: the leg joints and the kick
// counts too.
uint64_t full_hash(const World& w) {
  Fnv1a64 h;
  h.add(w.state_hash());
  for (int id = 0; id < kMaxRobots; ++id) {
    const RobotState& r = w.robot(id);
    for (double v : r.leg_rad) h.add(v);
    h.add(static_cast<int64_t>(r.kicks));
    h.add(static_cast<int64_t>(r.failed_kicks));
  }
  h.add(static_cast<uint64_t>(w.paused()));
  return h.value();
}

WorldDef legs_on_def(uint64_t seed) {
  WorldDef def;
  def.seed = seed;
  def.physics.legs_move_bodies = true;
  return def;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("legged-journal-test-" + std::to_string(getpid()) + "-" + name))
      .string();
}

// An in-process match: each robot's PWalk walks, turns, kicks and moves its
// head by a seeded plan; robots miss ticks; one sends a NaN now and then
// (refused); the "referee" places robots and the ball, pauses, resumes,
// (de)activates and ends every tick with a TICK_DONE. Each tick is
// journaled and applied the way the live loop does it; `live` gets
// full_hash of the world after every tick.
struct InProcessMatch {
  explicit InProcessMatch(uint64_t seed) : world(legs_on_def(seed)), rng(seed, 77) {}

  TickInputs next_inputs() {
    TickInputs in;
    in.tick = world.tick();
    std::array<bool, kMaxRobots> got{};
    for (int id = 0; id < kMaxRobots; ++id) {
      if (in.tick % 60 == 0) {
        const bool kick = id == 0 ? in.tick % 120 == 0 : rng.bernoulli(0.15);
        plans[id] = pw::default_params(kick ? WalkType::kKick : WalkType::kTrot);
        plans[id].forward_cm = rng.uniform(-6, 10);
        plans[id].left_cm = rng.uniform(-4, 4);
        plans[id].turn_ccw_deg = rng.uniform(-30, 30);
        plans[id].head_type = pw::kHeadAbsolute;
        plans[id].pan_deg = rng.uniform(-80, 80);
        plans[id].tilt_deg = rng.uniform(-40, 0);
      }
      walks[id].request(plans[id]);
      const auto frames = walks[id].next_tick();
      got[id] = !(id == 4 && in.tick % 37 < 3) && !rng.bernoulli(0.02);
      if (!got[id]) continue;
      WireCommand c;
      for (int k = 0; k < kSubstepsPerTick; ++k) {
        for (int j = 0; j < 12; ++j) c.leg_rad[k][j] = static_cast<float>(frames[k].leg_rad[j]);
      }
      c.walk_type = static_cast<uint8_t>(plans[id].walk_type);
      c.forward_m_per_step = static_cast<float>(plans[id].forward_cm / 100);
      c.step_period_s = 0.64f;
      c.head_tilt_rad = static_cast<float>(frames[4].head_tilt_rad);
      c.head_pan_rad = static_cast<float>(frames[4].head_pan_rad);
      c.mouth_rad = static_cast<float>(frames[4].mouth_rad);
      if (id == 2 && in.tick % 50 == 7) c.leg_rad[3][5] = std::numeric_limits<float>::quiet_NaN();
      in.commands[id] = c;
    }
    in.presence = next_presence(state.presence, got, kMaxRobots);
    auto control = [&](ControlKind kind) -> ControlInput& {
      ControlInput c;
      c.seq = ++seq;
      c.tick = static_cast<int32_t>(in.tick);
      c.kind = kind;
      in.controls.push_back(c);
      return in.controls.back();
    };
    if (in.tick % 97 == 5) {
      ControlInput& c = control(ControlKind::kPlaceRobot);
      c.robot_id = static_cast<uint16_t>(rng.below(kMaxRobots));
      c.x_m = rng.uniform(-1, 1);
      c.y_m = rng.uniform(-0.8, 0.8);
      c.heading_rad = rng.uniform(-3, 3);
    }
    if (in.tick % 120 == 0) {  // robot 0 kicks: the ball in its chest zone
      const Pose2D& me = world.robot(0).pose;
      const Vec2 at = me.to_parent({world.def().robot.body.length_m / 2 + 0.05, 0.0});
      ControlInput& c = control(ControlKind::kPlaceBall);
      c.x_m = at.x;
      c.y_m = at.y;
    }
    if (in.tick % 53 == 11) {
      ControlInput& c = control(ControlKind::kPlaceBall);
      c.x_m = rng.uniform(-0.5, 0.5);
      c.y_m = rng.uniform(-0.5, 0.5);
    }
    if (in.tick % 120 == 30) control(ControlKind::kPause);
    if (in.tick % 120 == 45) control(ControlKind::kResume);
    if (in.tick % 150 == 60 || in.tick % 150 == 100) {
      ControlInput& c = control(ControlKind::kSetActive);
      c.robot_id = 3;
      c.active = in.tick % 150 == 100;
    }
    control(ControlKind::kTickDone).game_revision = static_cast<uint32_t>(in.tick / 25);
    return in;
  }

  World world;
  RngStream rng;
  LoopState state;
  uint32_t seq = 0;
  std::array<pw::PWalk, kMaxRobots> walks;
  std::array<pw::ParaWalkParams, kMaxRobots> plans;
};

MatchHeader test_header(uint64_t seed) {
  MatchHeader h;
  h.seed = seed;
  h.camera_mode = "blobs";
  h.config_hash = 0xC0FFEE;
  return h;
}

// Plays `ticks` ticks (after the prelude) into a new journal at `path`;
// returns full_hash after each.
std::vector<uint64_t> play(const std::string& path, uint64_t seed, int ticks, InProcessMatch* m) {
  auto writer = WorldJournalWriter::create(path, test_header(seed));
  EXPECT_TRUE(writer.ok()) << writer.status().message();
  TickInputs prelude;
  prelude.tick = -1;
  prelude.controls.push_back({++m->seq, -1, ControlKind::kPlaceBall, 0, 0.3, -0.2, 0.0, false, 0});
  prelude.controls.push_back({++m->seq, -1, ControlKind::kTickDone, 0, 0, 0, 0, false, 1});
  EXPECT_TRUE((*writer)->write(prelude).ok());
  apply_tick(prelude, &m->world, &m->state);
  std::vector<uint64_t> hashes;
  for (int i = 0; i < ticks; ++i) {
    const TickInputs in = m->next_inputs();
    EXPECT_TRUE((*writer)->write(in).ok());
    apply_tick(in, &m->world, &m->state);
    hashes.push_back(full_hash(m->world));
  }
  return hashes;
}

TEST(WorldJournal, ReplayRebuildsTheLiveWorldAtEveryTick) {
  const std::string path = temp_path("replay");
  InProcessMatch live(11);
  const std::vector<uint64_t> hashes = play(path, 11, 900, &live);
  int kicks = 0;
  for (int id = 0; id < kMaxRobots; ++id) kicks += live.world.robot(id).kicks + live.world.robot(id).failed_kicks;

  auto contents = journal::read(path);
  ASSERT_TRUE(contents.ok());
  World rebuilt(legs_on_def(11));
  std::vector<uint64_t> replayed;
  int64_t last_before = -2;
  auto r = replay_journal(path, *contents, test_header(11), &rebuilt, [&](const World& w, const TickInputs& in) {
    EXPECT_EQ(w.tick(), in.tick);  // the world as tick t's frames saw it
    EXPECT_EQ(in.tick, last_before + 1 + (last_before == -2 ? 1 : 0));
    last_before = in.tick;
    if (in.tick > 0) replayed.push_back(full_hash(w));
  });
  ASSERT_TRUE(r.ok()) << r.status().message();
  replayed.push_back(full_hash(rebuilt));
  ASSERT_EQ(replayed.size(), hashes.size());
  for (size_t i = 0; i < hashes.size(); ++i) ASSERT_EQ(replayed[i], hashes[i]) << "tick " << i + 1;
  EXPECT_EQ(*r->last_tick, 899);
  EXPECT_EQ(r->next_tick(), 900);
  EXPECT_EQ(rebuilt.tick(), 900);
  EXPECT_EQ(r->state.controls_applied, live.state.controls_applied);
  EXPECT_EQ(r->state.game_revision, live.state.game_revision);
  EXPECT_EQ(r->state.presence.absent, live.state.presence.absent);
  EXPECT_EQ(r->state.presence.misses, live.state.presence.misses);
  EXPECT_FALSE(r->state.ended);
  std::filesystem::remove(path);
  // The plan kicks, and bodies moved: the replay covered real play.
  EXPECT_GT(kicks, 0);
  EXPECT_GT(std::abs(live.world.robot(0).pose.x_m - default_start_pose(FieldModel(), *RobotId::from_wire(0)).x_m) +
                std::abs(live.world.robot(0).pose.y_m - default_start_pose(FieldModel(), *RobotId::from_wire(0)).y_m),
            0.05);
}

TEST(WorldJournal, ATornTailIsCutAndTheJournalGoesOnFromTheLastWholeTick) {
  const std::string path = temp_path("torn");
  InProcessMatch live(5);
  const std::vector<uint64_t> hashes = play(path, 5, 200, &live);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 17);  // the last record (tick 199), torn

  auto contents = journal::read(path);
  ASSERT_TRUE(contents.ok());
  EXPECT_TRUE(contents->torn_tail);
  World rebuilt(legs_on_def(5));
  auto r = replay_journal(path, *contents, test_header(5), &rebuilt);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(*r->last_tick, 198);
  EXPECT_EQ(full_hash(rebuilt), hashes[198]);

  // Going on: tick 199 again (the same inputs, so the same world), then more.
  InProcessMatch again(5);
  play(temp_path("scratch"), 5, 199, &again);
  std::filesystem::remove(temp_path("scratch"));
  ASSERT_EQ(full_hash(again.world), full_hash(rebuilt));
  auto writer = WorldJournalWriter::append_to(path, *contents, r->codec);
  ASSERT_TRUE(writer.ok()) << writer.status().message();
  std::vector<uint64_t> more;
  for (int i = 0; i < 20; ++i) {
    const TickInputs in = again.next_inputs();
    ASSERT_TRUE((*writer)->write(in).ok());
    apply_tick(in, &again.world, &again.state);
    more.push_back(full_hash(again.world));
  }
  writer->reset();
  auto reread = journal::read(path);
  ASSERT_TRUE(reread.ok());
  EXPECT_FALSE(reread->torn_tail);
  World second(legs_on_def(5));
  auto r2 = replay_journal(path, *reread, test_header(5), &second);
  ASSERT_TRUE(r2.ok()) << r2.status().message();
  EXPECT_EQ(*r2->last_tick, 218);
  EXPECT_EQ(full_hash(second), more.back());
  EXPECT_EQ(hashes[199], more.front());  // tick 199 replayed live gives what it gave the first time
  std::filesystem::remove(path);
}

TEST(WorldJournal, AJournalOfAnotherMatchOrNotAWorldJournalIsRefused) {
  const std::string path = temp_path("other");
  InProcessMatch live(8);
  play(path, 8, 10, &live);
  auto contents = journal::read(path);
  ASSERT_TRUE(contents.ok());
  World w(legs_on_def(9));
  auto r = replay_journal(path, *contents, test_header(9), &w);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("written for another match: seed 8 in the journal, 9 here"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(w.tick(), 0);

  // A journal whose first record is not a worldsim header (a referee's).
  journal::Contents foreign = *contents;
  foreign.records.front().type = 7;
  World w2(legs_on_def(8));
  auto r2 = replay_journal(path, foreign, test_header(8), &w2);
  ASSERT_FALSE(r2.ok());
  EXPECT_NE(r2.status().message().find("not a worldsim journal"), std::string::npos);

  // Records out of order.
  journal::Contents gap = *contents;
  gap.records.erase(gap.records.begin() + 3);
  World w3(legs_on_def(8));
  auto r3 = replay_journal(path, gap, test_header(8), &w3);
  ASSERT_FALSE(r3.ok());
  EXPECT_NE(r3.status().message().find("where tick 1 was due"), std::string::npos) << r3.status().message();
  std::filesystem::remove(path);
}

TEST(WorldJournal, TheEndStopsTheReplayAndNothingMayFollowIt) {
  World w(legs_on_def(1));
  LoopState state;
  TickInputs end;
  end.tick = 0;
  end.controls.push_back({1, 0, ControlKind::kEnd, 0, 0, 0, 0, false, 0});
  apply_tick(end, &w, &state);
  EXPECT_TRUE(state.ended);
  EXPECT_EQ(w.tick(), 0);  // no step after the END
  EXPECT_EQ(state.controls_applied, 1u);
}

}  // namespace
}  // namespace legged::worldsim
