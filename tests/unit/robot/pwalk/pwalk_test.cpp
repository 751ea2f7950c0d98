// PWalk end to end: joints through FK, gait pairing, commitment to the
// half cycle, canter, head, kick, odometry, determinism.
#include "robot/motion/pwalk/pwalk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/body/body_geometry.h"
#include "common/body/leg_kinematics.h"
#include "common/core/geometry.h"
#include "robot/motion/pwalk/kick.h"

namespace legged::robot::pwalk {
namespace {

struct Sample {
  JointFrame joints;
  FrameTrace trace;
};

// Runs ticks with the same request each tick (as behaviour does).
std::vector<Sample> run(PWalk& walk, const ParaWalkParams& p, int ticks) {
  std::vector<Sample> out;
  for (int i = 0; i < ticks; ++i) {
    walk.request(p);
    const auto frames = walk.next_tick();
    for (int f = 0; f < kFramesPerTick; ++f) out.push_back({frames[f], walk.last_tick_trace()[f]});
  }
  return out;
}

// The paw of one leg, from the output joints through FK and back to the
// leg's ground frame with the stance the request asked for.
body::GroundPointMm paw_from_joints(const JointFrame& j, int leg, const ParaWalkParams& p, double canter_mm = 0.0) {
  const body::LegAngles a{j.leg_rad[3 * leg], j.leg_rad[3 * leg + 1], j.leg_rad[3 * leg + 2]};
  const body::LegPointMm q = body::leg_fk(a, body::leg_model(leg));
  return body::leg_to_ground(q, (body::is_front(leg) ? p.hf_mm : p.hb_mm) + canter_mm,
                             body::body_pitch_rad(p.hf_mm, p.hb_mm));
}

bool on_ground(const body::GroundPointMm& g) { return std::abs(g.h_mm) < 1e-6; }

TEST(PWalk, ForwardGroundStrokeMovesThePawBackAtConstantSpeed) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(4.0, 0, 0);  // trot, PG 80
  const std::vector<Sample> s = run(walk, p, 64);      // 320 frames = 2 cycles
  std::vector<double> f;
  // FL's second cycle, ground frames only, measured from the joints.
  for (size_t i = 160; i < s.size(); ++i) {
    const body::GroundPointMm g = paw_from_joints(s[i].joints, body::kFrontLeft, p);
    if (on_ground(g)) f.push_back(g.f_mm);
  }
  ASSERT_GE(f.size(), 80u);
  for (size_t i = 1; i < f.size(); ++i) {
    if (f[i] > f[i - 1]) continue;  // the next stroke started (wrapped)
    EXPECT_NEAR(f[i - 1] - f[i], 40.0 / 80.0, 1e-6) << i;
  }
}

TEST(PWalk, GroundStrokeLastsAsLongAsTheAirReturn) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(WalkType::kFastTrot, 4, 0, 0, 73, 97, 16, 19, 33, 20, -35, 20);  // PG 65
  const std::vector<Sample> s = run(walk, p, 26);  // 130 frames = one cycle
  int ground = 0, air = 0;
  for (const Sample& x : s) (on_ground(x.trace.paw[body::kRearLeft]) ? ground : air)++;
  EXPECT_EQ(ground, 65);
  EXPECT_EQ(air, 65);
}

TEST(PWalk, DiagonalLegsAreOnTheGroundTogetherWhileTheOtherPairIsInTheAir) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(3.0, 1.0, 5.0);
  const std::vector<Sample> s = run(walk, p, 64);
  int checked = 0;
  for (const Sample& x : s) {
    std::array<body::GroundPointMm, body::kNumLegs> g;
    for (int leg = 0; leg < body::kNumLegs; ++leg) g[leg] = paw_from_joints(x.joints, leg, p);
    EXPECT_EQ(on_ground(g[body::kFrontLeft]), on_ground(g[body::kRearRight]));
    EXPECT_EQ(on_ground(g[body::kFrontRight]), on_ground(g[body::kRearLeft]));
    // Corners (liftoff/touchdown) are the only frames with both pairs down.
    if (!(on_ground(g[body::kFrontLeft]) && on_ground(g[body::kFrontRight]))) {
      EXPECT_NE(on_ground(g[body::kFrontLeft]), on_ground(g[body::kFrontRight]));
      ++checked;
    }
  }
  EXPECT_GE(checked, 300);
}

TEST(PWalk, NewRequestMidStrokeWaitsForTheNextHomePosition) {
  PWalk walk;
  run(walk, make_para_walk(4.0, 0, 0), 4);                                       // 20 frames into an 80-frame half
  const std::vector<Sample> turned = run(walk, make_para_walk(0, 0, 30.0), 12);  // frames 21..80
  PWalk reference;
  run(reference, make_para_walk(4.0, 0, 0), 4);
  const std::vector<Sample> straight = run(reference, make_para_walk(4.0, 0, 0), 12);
  for (size_t i = 0; i < turned.size(); ++i) {
    for (int j = 0; j < 12; ++j) ASSERT_EQ(turned[i].joints.leg_rad[j], straight[i].joints.leg_rad[j]) << i;
  }
  EXPECT_EQ(walk.active_walk().turn_ccw_deg, 0.0);
  run(walk, make_para_walk(0, 0, 30.0), 1);  // frame 81: the new half cycle
  EXPECT_EQ(walk.active_walk().turn_ccw_deg, 30.0);
  EXPECT_EQ(walk.active_walk().forward_cm, 0.0);
}

TEST(PWalk, TurnOnlyMovesLeftAndRightPawsOppositeWaysForeAndAft) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(0, 0, 20.0);
  const std::vector<Sample> s = run(walk, p, 16);  // one half cycle, frames 1..80
  auto f_at = [&](int frame, int leg) { return paw_from_joints(s[frame - 1].joints, leg, p).f_mm; };
  // Frames 1..40: FL and RR on the ground; 40..80: FR and RL. Turning CCW,
  // the body rotates over the stance paws, so relative to the body a left
  // paw moves forward and a right paw back.
  ASSERT_TRUE(on_ground(s[0].trace.paw[body::kFrontLeft]) && on_ground(s[39].trace.paw[body::kFrontLeft]));
  ASSERT_TRUE(on_ground(s[39].trace.paw[body::kFrontRight]) && on_ground(s[79].trace.paw[body::kFrontRight]));
  EXPECT_GT(f_at(40, body::kFrontLeft) - f_at(1, body::kFrontLeft), 5.0);
  EXPECT_LT(f_at(40, body::kRearRight) - f_at(1, body::kRearRight), -5.0);
  EXPECT_LT(f_at(80, body::kFrontRight) - f_at(40, body::kFrontRight), -5.0);
  EXPECT_GT(f_at(80, body::kRearLeft) - f_at(40, body::kRearLeft), 5.0);
}

double stance_body_height_range_mm(const ParaWalkParams& p) {
  PWalk walk;
  const std::vector<Sample> s = run(walk, p, 52);  // two 130-frame cycles at PG 65
  double lo = 1e9, hi = -1e9;
  for (const Sample& x : s) {
    for (int leg : {body::kFrontLeft, body::kFrontRight}) {
      if (!on_ground(x.trace.paw[leg])) continue;
      // Shoulder height above a stance paw, from the output joints.
      const body::LegAngles a{x.joints.leg_rad[3 * leg], x.joints.leg_rad[3 * leg + 1], x.joints.leg_rad[3 * leg + 2]};
      const body::LegPointMm q = body::leg_fk(a, body::leg_model(leg));
      const double pitch = body::body_pitch_rad(p.hf_mm, p.hb_mm);
      const double height = q.x_mm * std::sin(pitch) + q.y_mm * std::cos(pitch);
      lo = std::min(lo, height);
      hi = std::max(hi, height);
    }
  }
  return hi - lo;
}

TEST(PWalk, CanterRaisesAndLowersTheBodyTenMillimetresForFastTrotOnly) {
  ParaWalkParams fast = default_params(WalkType::kFastTrot);
  fast.forward_cm = 4.0;
  EXPECT_NEAR(stance_body_height_range_mm(fast), 10.0, 0.01);
  ParaWalkParams trot = fast;
  trot.walk_type = WalkType::kTrot;
  EXPECT_NEAR(stance_body_height_range_mm(trot), 0.0, 1e-6);
}

TEST(PWalk, RelativeHeadMoveArrivesInFiveEqualIncrements) {
  PWalk walk;
  walk.request(make_para_head(kHeadAbsolute, -40, 0));
  walk.next_tick();
  walk.request(make_para_head(kHeadRelative, 10, 0));
  const auto frames = walk.next_tick();
  for (int i = 0; i < kFramesPerTick; ++i) {
    EXPECT_NEAR(rad_to_deg(frames[i].head_tilt_rad), -40 + 2.0 * (i + 1), 1e-9) << i;
    EXPECT_EQ(frames[i].head_roll_rad, 0.0);
  }
  // Held afterwards.
  EXPECT_NEAR(rad_to_deg(walk.next_tick()[0].head_tilt_rad), -30, 1e-9);
}

TEST(PWalk, HeadTargetsAreClampedToTheHeadLimits) {
  PWalk walk;
  walk.request(make_para_head(kHeadAbsolute, 30, -150));
  const auto frames = walk.next_tick();
  EXPECT_NEAR(rad_to_deg(frames[0].head_tilt_rad), 3, 1e-3);
  EXPECT_NEAR(rad_to_deg(frames[0].head_pan_rad), -93, 1e-3);
  walk.request(make_para_head(kHeadAbsoluteSteps, -80, 93));
  const auto stepped = walk.next_tick();
  EXPECT_NEAR(rad_to_deg(stepped[0].head_pan_rad), -93 + 186.0 / 5, 1e-3);
  EXPECT_NEAR(rad_to_deg(stepped[4].head_pan_rad), 93, 1e-3);
}

TEST(PWalk, HeadOnlyRequestLeavesLegsAtTheirLastHomePosition) {
  PWalk walk;
  run(walk, make_para_walk(4.0, 0, 0), 1);                                               // commits frames 1..80
  const std::vector<Sample> rest = run(walk, make_para_head(kHeadRelative, -1, 1), 15);  // frames 6..80
  ASSERT_TRUE(rest.back().trace.walking);
  const JointFrame home = rest.back().joints;  // FL/RR at the top middle, FR/RL at the bottom middle
  const std::vector<Sample> s = run(walk, make_para_head(kHeadRelative, -1, 1), 20);
  for (const Sample& x : s) {
    EXPECT_EQ(x.joints.leg_rad, home.leg_rad);
    EXPECT_FALSE(x.trace.walking);
  }
  EXPECT_LT(s.back().joints.head_tilt_rad, s.front().joints.head_tilt_rad);
  EXPECT_EQ(walk.last_tick_odometry().dx_m, 0.0);
}

TEST(PWalk, KickPlaysItsTwoPosesInSequence) {
  PWalk walk;
  ParaWalkParams kick;
  kick.walk_type = WalkType::kKick;
  const std::vector<Sample> s = run(walk, kick, 12);  // 60 frames from standing
  for (int i = 0; i < kKickFramesPerSet; ++i) EXPECT_EQ(s[i].joints.leg_rad, kick_sets_rad()[0]);
  for (int i = kKickFramesPerSet; i < kKickFrames; ++i) EXPECT_EQ(s[i].joints.leg_rad, kick_sets_rad()[1]);
  EXPECT_NE(kick_sets_rad()[0], kick_sets_rad()[1]);
}

TEST(PWalk, InvalidRequestIsRefusedAndThePreviousOneStays) {
  PWalk walk;
  walk.request(make_para_walk(2.0, 0, 0));
  ParaWalkParams bad = make_para_walk(2.0, 0, 0);
  bad.pg = 63;
  walk.request(bad);
  EXPECT_EQ(walk.last_request_status().message(), "pg: 63 is not a positive multiple of 5");
  walk.next_tick();
  EXPECT_EQ(walk.active_walk().pg, 80);
  EXPECT_EQ(walk.active_walk().forward_cm, 2.0);
}

TEST(PWalk, OdometrySumsToTheCommandedStepPerStepPeriod) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(WalkType::kFastTrot, 4, 0, 0, 65, 73, 97, 16, 19, 33, 20, -35, 20, 0, 0, 0, 0);
  double x = 0, y = 0, heading = 0;
  for (int tick = 0; tick < 13; ++tick) {  // 65 frames = 0.52 s = one step
    walk.request(p);
    walk.next_tick();
    const Odometry o = walk.last_tick_odometry();
    x += o.dx_m;
    y += o.dy_m;
    heading += o.dheading_rad;
  }
  EXPECT_NEAR(x, 0.04, 1e-12);
  EXPECT_NEAR(y, 0.0, 1e-12);
  EXPECT_NEAR(heading, 0.0, 1e-12);
}

TEST(PWalk, OdometryGoesThroughTheCalibration) {
  PWalkConfig config;
  config.calibration[gait_index(WalkType::kTrot)].forward_gain = 0.5;
  config.calibration[gait_index(WalkType::kTrot)].turn_gain = 2.0;
  config.calibration[gait_index(WalkType::kFastTrot)].forward_gain = 3.0;  // another walk type's: not used
  PWalk walk(config);
  double x = 0, heading = 0;
  for (int tick = 0; tick < 16; ++tick) {  // one 80-frame trot step
    walk.request(make_para_walk(4.0, 0, 10.0));
    walk.next_tick();
    x += walk.last_tick_odometry().dx_m;
    heading += walk.last_tick_odometry().dheading_rad;
  }
  EXPECT_NEAR(heading, deg_to_rad(20.0), 1e-9);
  EXPECT_NEAR(x, 0.02, 1e-3);  // 2 cm along an arc turning 20 degrees
}

TEST(PWalk, SameRequestsGiveTheSameFrames) {
  auto script = [](PWalk& w) {
    std::vector<JointFrame> out;
    for (int tick = 0; tick < 200; ++tick) {
      const double f = 4.0 * std::sin(tick * 0.05);
      w.request(tick % 50 < 25 ? make_para_walk(f, 1.0, -10.0)
                               : make_para_walk(WalkType::kFastTrot, f, 0, 15, 73, 97, 16, 19, 33, 20, -35, 20));
      if (tick % 7 == 0) w.request(make_para_head(kHeadRelative, -3, 4));
      for (const JointFrame& j : w.next_tick()) out.push_back(j);
    }
    return out;
  };
  PWalk a, b;
  const std::vector<JointFrame> ra = script(a), rb = script(b);
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].leg_rad, rb[i].leg_rad) << i;
    EXPECT_EQ(ra[i].head_pan_rad, rb[i].head_pan_rad) << i;
    for (double v : ra[i].leg_rad) ASSERT_TRUE(std::isfinite(v));
  }
}

// Trot strokes of the appendix's ranges stay inside the workspace of the
// DESIGN leg sizes. The fast trot's low stance (hF 73, hB 97 mm) folds the
// knees past about 120 degrees once a paw is lifted, where the upper limb is
// so nearly horizontal (v under 40 mm) that a sideways spread of 20 mm or
// more would need A1 > 90; IK clamps there (reported), but every ground
// point, the part that moves the body, is reached exactly.
TEST(PWalk, AppendixStrokesStayInsideTheWorkspaceOnTheGround) {
  for (const ParaWalkParams& p : {make_para_walk(4, 0, 0), make_para_walk(0, 4, 0), make_para_walk(0, -4, 0),
                                  make_para_walk(0, 0, 30), make_para_walk(-4, 0, 0), make_para_walk(3, 2, -20)}) {
    for (WalkType type : {WalkType::kFastTrot, WalkType::kTrot}) {
      ParaWalkParams q = default_params(type);
      q.forward_cm = p.forward_cm;
      q.left_cm = p.left_cm;
      q.turn_ccw_deg = p.turn_ccw_deg;
      PWalk walk;
      for (const Sample& x : run(walk, q, 40)) {
        for (int leg = 0; leg < body::kNumLegs; ++leg) {
          const bool allowed = type == WalkType::kFastTrot && !on_ground(x.trace.paw[leg]);
          if (!allowed) {
            EXPECT_FALSE(x.trace.clamped[leg]) << walk_type_name(type) << " leg " << leg << " step " << x.trace.step;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace legged::robot::pwalk
