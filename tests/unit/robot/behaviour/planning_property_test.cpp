// Properties of the path planner over random seeded layouts: a found path
// never enters a circle, never bends within the edge margin, starts at the
// robot and ends at the destination; and a point robot that re-plans every
// tick and walks toward the waypoint reaches its goal without ever coming
// closer than the clearance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/core/rng.h"
#include "common/field/field_model.h"
#include "robot/behaviour/planning/field_margin.h"
#include "robot/behaviour/planning/path_planner.h"

namespace legged::robot::behaviour::planning {
namespace {

const FieldModel kField;

struct Layout {
  Vec2 from, to;
  std::vector<Vec2> obstacles;
};

// Robot and destination at least the margin inside the field; the robot
// outside every circle (with a centimetre to spare); 0..max obstacles,
// each anywhere or near the straight line; the destination anywhere
// (inside a circle too).
Layout random_layout(RngStream& rng, const PlannerParams& p, int max_obstacles) {
  auto point_inside = [&](double margin_m) {
    for (;;) {
      const Vec2 v{rng.uniform(-kField.half_length_m(), kField.half_length_m()),
                   rng.uniform(-kField.half_width_m(), kField.half_width_m())};
      if (distance_inside_field_m(kField, v) >= margin_m) return v;
    }
  };
  Layout l;
  const int n = static_cast<int>(rng.below(static_cast<uint64_t>(max_obstacles) + 1));
  l.to = point_inside(p.edge_margin_m);
  for (;;) {
    l.obstacles.clear();
    l.from = point_inside(p.edge_margin_m);
    // Half the obstacles near the straight line, so detours are common.
    for (int i = 0; i < n; ++i) {
      if (rng.bernoulli(0.5)) {
        const Vec2 on_line = l.from + (l.to - l.from) * rng.uniform(0.1, 0.9);
        l.obstacles.push_back(on_line + Vec2{rng.normal(0.0, 0.15), rng.normal(0.0, 0.15)});
      } else {
        l.obstacles.push_back(point_inside(0.0));
      }
    }
    bool clear = true;
    for (const Vec2& o : l.obstacles) clear = clear && (l.from - o).norm() > p.clearance_m * 1.05 + 0.01;
    if (clear) return l;
  }
}

void expect_path_keeps_out(const PathPlan& plan, const Layout& l, const PlannerParams& p, uint64_t trial) {
  ASSERT_GE(plan.path_m.size(), 2u) << "trial " << trial;
  EXPECT_EQ(plan.path_m.front().x, l.from.x) << "trial " << trial;
  EXPECT_EQ(plan.path_m.front().y, l.from.y) << "trial " << trial;
  EXPECT_EQ(plan.path_m.back().x, plan.goal_m.x) << "trial " << trial;
  EXPECT_EQ(plan.path_m.back().y, plan.goal_m.y) << "trial " << trial;
  EXPECT_EQ(plan.waypoint_m.x, plan.path_m[1].x) << "trial " << trial;
  for (size_t s = 0; s + 1 < plan.path_m.size(); ++s) {
    for (const Vec2& o : l.obstacles) {
      EXPECT_GE(distance_point_segment(o, plan.path_m[s], plan.path_m[s + 1]), p.clearance_m - 1e-6)
          << "trial " << trial << " segment " << s;
    }
    // Both ends of every leg inside the margin: the whole leg is (the
    // field less its margin is convex).
    EXPECT_GE(distance_inside_field_m(kField, plan.path_m[s + 1]), p.edge_margin_m - 1e-6)
        << "trial " << trial << " vertex " << s + 1 << " of " << plan.path_m.size() << (plan.direct ? " direct" : "")
        << (plan.goal_moved ? " goal moved" : "");
  }
  if (plan.direct) {
    EXPECT_EQ(plan.path_m.size(), 2u);
    EXPECT_EQ(plan.deviation_m, 0.0);
  } else {
    EXPECT_GE(plan.deviation_m, -1e-9);
  }
  if (!plan.goal_moved) {
    EXPECT_EQ(plan.goal_m.x, l.to.x);
    EXPECT_EQ(plan.goal_m.y, l.to.y);
  } else {
    for (const Vec2& o : l.obstacles) {
      EXPECT_GE((plan.goal_m - o).norm(), p.clearance_m - 1e-6);
    }
  }
}

TEST(PathPlannerProperty, AFoundPathNeverEntersACircleNorLeavesTheMargin) {
  const PlannerParams p;
  RngStream rng(20260615, 1);
  int found = 0, direct = 0, detours = 0, escapes = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    const Layout l = random_layout(rng, p, 2);
    const PlanReport r = plan_path_report(kField, l.from, l.to, l.obstacles, p);
    const PathPlan& plan = r.plan;
    if (!plan.found) {
      EXPECT_FALSE(plan.problem.empty());
      continue;
    }
    ++found;
    if (plan.escaping) {
      // Outside every circle yet inside the hull of two overlapping ones
      // (the notch between them): stepping out is all the plan says.
      ++escapes;
      EXPECT_EQ(plan.path_m.size(), 2u);
      continue;
    }
    direct += plan.direct;
    detours += !plan.direct;
    expect_path_keeps_out(plan, l, p, static_cast<uint64_t>(t));
    // Least deviation among the candidates that survived the rules.
    for (const CandidatePath& c : r.candidates) {
      if (c.rejection == Rejection::kNone) {
        EXPECT_LE(plan.deviation_m, c.deviation_m + 1e-12) << "trial " << t;
      }
    }
    // Direct exactly when the straight segment keeps the clearance.
    bool straight_clear = true;
    for (const Vec2& o : l.obstacles) {
      straight_clear = straight_clear && distance_point_segment(o, l.from, plan.goal_m) >= p.clearance_m - 1e-7;
    }
    EXPECT_EQ(plan.direct, straight_clear) << "trial " << t;
  }
  std::printf("[ figures  ] %d layouts: %d found (%d direct, %d round obstacles, %d stepping out of a notch)\n", trials,
              found, direct, detours, escapes);
  EXPECT_GT(detours, trials / 4);  // the layouts exercise the candidates, not only the straight line
}

TEST(PathPlannerProperty, UpToFourObstaclesAndAWiderClearance) {
  PlannerParams p;
  p.clearance_m = 0.4;
  p.edge_margin_m = 0.1;
  RngStream rng(20260615, 2);
  const int trials = 1500;
  int checked = 0;
  for (int t = 0; t < trials; ++t) {
    const Layout l = random_layout(rng, p, kMaxPlannedObstacles);
    const PathPlan plan = plan_path(kField, l.from, l.to, l.obstacles, p);
    if (plan.found && !plan.escaping) {
      ++checked;
      expect_path_keeps_out(plan, l, p, static_cast<uint64_t>(t));
    }
  }
  std::printf("[ figures  ] %d layouts of up to %d obstacles: %d paths checked\n", trials, kMaxPlannedObstacles,
              checked);
  EXPECT_GT(checked, trials / 2);
}

// A point robot walking 4 cm a tick toward the waypoint, re-planning every
// tick: it must arrive (no dithering between sides) and keep the clearance.
TEST(PathPlannerProperty, ReplanningEveryStepReachesTheGoalKeepingClear) {
  const PlannerParams p;
  RngStream rng(20260615, 3);
  int attempted = 0, arrived = 0, stuck = 0;
  for (int t = 0; t < 300; ++t) {
    const Layout l = random_layout(rng, p, 2);
    const PathPlan first = plan_path(kField, l.from, l.to, l.obstacles, p);
    if (!first.found) continue;
    ++attempted;
    Vec2 at = l.from;
    bool done = false;
    for (int step = 0; step < 400 && !done; ++step) {
      const PathPlan plan = plan_path(kField, at, l.to, l.obstacles, p);
      if (!plan.found) {
        ++stuck;
        break;
      }
      const Vec2 to_wp = plan.waypoint_m - at;
      const double d = to_wp.norm();
      at = d <= 0.04 ? plan.waypoint_m : at + to_wp * (0.04 / d);
      for (const Vec2& o : l.obstacles) {
        ASSERT_GE((at - o).norm(), p.clearance_m - 1e-6) << "trial " << t;
      }
      done = (at - plan.goal_m).norm() < 1e-9 && plan.direct;
    }
    arrived += done;
  }
  std::printf("[ figures  ] walked %d layouts: %d arrived, %d lost their path\n", attempted, arrived, stuck);
  EXPECT_EQ(arrived, attempted);
}

// The same walk while the obstacle map is noisy (seed 9.2.4, "Problems":
// the obstacles' field coordinates are noisy): each tick the planner sees
// every obstacle displaced by a fresh N(0, 3 cm) in x and y. Walking to a
// destination clear of every circle, the walker must arrive; no walker may
// come closer to a true obstacle than the clearance less three standard
// deviations. Destinations inside a circle (moved by the planner, so they
// move with the noise) are walked too and their arrivals reported: there
// the plan can flip between ways round when a bend sits on the edge margin
// (docs/planning.md, Limits).
class NoisyMapWalk : public ::testing::TestWithParam<bool> {};

TEST_P(NoisyMapWalk, StillLeadsToTheGoal) {
  const bool sticky = GetParam();  // pass the last plan's sides back as the preferred ones
  const PlannerParams p;
  constexpr double kNoiseM = 0.03;
  RngStream rng(20260615, 4);
  RngStream noise(20260615, 5);
  int clear_walked = 0, clear_arrived = 0, moved_walked = 0, moved_arrived = 0;
  double closest_m = 1e9;
  for (int t = 0; t < 300; ++t) {
    const Layout l = random_layout(rng, p, 2);
    const PathPlan first = plan_path(kField, l.from, l.to, l.obstacles, p);
    if (!first.found) continue;
    Vec2 at = l.from;
    bool done = false;
    std::vector<Side> last_sides;
    for (int step = 0; step < 400 && !done; ++step) {
      std::vector<Vec2> seen = l.obstacles;
      for (Vec2& o : seen) o = o + Vec2{noise.normal(0.0, kNoiseM), noise.normal(0.0, kNoiseM)};
      const PathPlan plan = plan_path(kField, at, l.to, seen, p, sticky ? last_sides : std::vector<Side>{});
      if (!plan.sides.empty()) last_sides = plan.sides;
      if (!plan.found) continue;  // stand this tick; the next estimate may differ
      const Vec2 to_wp = plan.waypoint_m - at;
      const double d = to_wp.norm();
      at = d <= 0.04 ? plan.waypoint_m : at + to_wp * (0.04 / d);
      for (const Vec2& o : l.obstacles) closest_m = std::min(closest_m, (at - o).norm());
      done = plan.direct && (at - plan.goal_m).norm() < 1e-9;
    }
    (first.goal_moved ? moved_walked : clear_walked) += 1;
    (first.goal_moved ? moved_arrived : clear_arrived) += done;
  }
  std::printf("[ figures  ] noisy map%s: clear destinations %d of %d arrived, moved ones %d of %d; closest %.3f m\n",
              sticky ? ", sticky sides" : "", clear_arrived, clear_walked, moved_arrived, moved_walked, closest_m);
  EXPECT_EQ(clear_arrived, clear_walked);
  EXPECT_GE(closest_m, p.clearance_m - 3 * kNoiseM);
}

INSTANTIATE_TEST_SUITE_P(PathPlannerProperty, NoisyMapWalk, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Sticky" : "Memoryless"; });

}  // namespace
}  // namespace legged::robot::behaviour::planning
