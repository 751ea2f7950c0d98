// Monte Carlo localisation with sensor resetting on the simulated scenario.
#include "robot/localisation/mcl/mcl_localiser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim_scenario.h"

namespace legged::robot::localisation {
namespace {

using testing::position_error_m;
using testing::Scenario;
using testing::scripted_motion;
using testing::SimFrame;

MclLocaliser make_mcl(const Scenario& sim, uint64_t seed, bool resetting = true) {
  MclParams p;
  p.sensor_resetting = resetting;
  return MclLocaliser(sim.landmarks(), p, RngStream(seed, RngEntity::kRobotBase, 1));
}

SimFrame run_frame(Scenario& sim, MclLocaliser& mcl, int f) {
  const SimFrame frame = sim.step(scripted_motion(f));
  mcl.odometry(frame.reported.dx_m, frame.reported.dy_m, frame.reported.dheading_rad);
  mcl.observe(frame.observations);
  return frame;
}

constexpr int kFramesPerS = 25;

TEST(MclLocaliser, ConvergesFromAUniformStartOnTheScriptedPath) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    testing::SimParams sp;
    sp.seed = seed;
    Scenario sim(sp);
    MclLocaliser mcl = make_mcl(sim, seed);
    double sum = 0, worst = 0;
    int n = 0, first_within = -1;
    for (int f = 0; f < 20 * kFramesPerS; ++f) {
      const SimFrame frame = run_frame(sim, mcl, f);
      const double err = position_error_m(mcl.estimate(), frame.truth);
      if (first_within < 0 && err < 0.15) first_within = f;
      if (f >= 5 * kFramesPerS) {
        sum += err;
        worst = std::max(worst, err);
        ++n;
      }
    }
    const RobotPoseEstimate e = mcl.estimate();
    std::printf(
        "MCL seed %llu: first within 15 cm at %.2f s; after 5 s mean %.3f m, worst %.3f m; "
        "final conf %.0f\n",
        static_cast<unsigned long long>(seed), first_within / 25.0, sum / n, worst, e.confidence);
    EXPECT_LT(sum / n, 0.15);
    EXPECT_LT(position_error_m(e, sim.truth()), 0.15);
    EXPECT_GT(e.confidence, 300.0);
  }
}

// Frames until the estimate is within 20 cm for 10 frames in a row, or -1.
int frames_to_recover_after_kidnap(bool resetting, uint64_t seed, int max_frames) {
  testing::SimParams sp;
  sp.seed = seed;
  Scenario sim(sp);
  MclLocaliser mcl = make_mcl(sim, seed, resetting);
  mcl.reset(sim.truth());  // tracking from a known start, then kidnapped
  int f = 0;
  for (; f < 10 * kFramesPerS; ++f) run_frame(sim, mcl, f);
  EXPECT_LT(position_error_m(mcl.estimate(), sim.truth()), 0.15);
  // Picked up and put down 1.2 m away, turned around; no odometry for it.
  sim.kidnap({-0.6, 0.0, -kPi / 2});
  int streak = 0;
  for (int k = 0; k < max_frames; ++k, ++f) {
    const SimFrame frame = run_frame(sim, mcl, f);
    streak = position_error_m(mcl.estimate(), frame.truth) < 0.2 ? streak + 1 : 0;
    if (streak == 10) return k - 9;
  }
  return -1;
}

TEST(MclLocaliser, SensorResettingRecoversFromAKidnapWithinFiveSeconds) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const int with = frames_to_recover_after_kidnap(true, seed, 5 * kFramesPerS);
    const int without = frames_to_recover_after_kidnap(false, seed, 30 * kFramesPerS);
    std::printf("kidnap seed %llu: recovered after %.2f s with resetting, %s without\n",
                static_cast<unsigned long long>(seed), with / 25.0,
                without < 0 ? "not within 30 s" : (std::to_string(without / 25.0) + " s").c_str());
    EXPECT_GE(with, 0);
    EXPECT_LE(with, 5 * kFramesPerS);
    EXPECT_TRUE(without < 0 || without > 2 * with) << "without resetting: " << without;
  }
}

TEST(MclLocaliser, IsDeterministicForASeed) {
  auto run = [](uint64_t seed) {
    testing::SimParams sp;
    sp.seed = 9;
    Scenario sim(sp);
    MclLocaliser mcl = make_mcl(sim, seed);
    for (int f = 0; f < 100; ++f) run_frame(sim, mcl, f);
    return mcl.estimate();
  };
  const RobotPoseEstimate a = run(4), b = run(4), c = run(5);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heading_rad, b.heading_rad);
  EXPECT_EQ(a.confidence, b.confidence);
  EXPECT_NE(a.x_m, c.x_m);
}

TEST(MclLocaliser, ResetConcentratesTheParticlesOnThePose) {
  Scenario sim;
  MclLocaliser mcl = make_mcl(sim, 1);
  mcl.reset({0.4, -0.2, 1.0});
  const RobotPoseEstimate e = mcl.estimate();
  EXPECT_NEAR(e.x_m, 0.4, 0.01);
  EXPECT_NEAR(e.y_m, -0.2, 0.01);
  EXPECT_NEAR(e.heading_rad, 1.0, 0.01);
  EXPECT_GT(e.confidence, 800.0);
}

TEST(ParticleSet, LowVarianceResamplingKeepsProportionsAndBestClusterPicksTheHeavierMode) {
  std::vector<Particle> in;
  for (int i = 0; i < 100; ++i) in.push_back({i < 50 ? 1.0 : -1.0, 0.5, 0.0, i < 50 ? 3.0 : 1.0});
  RngStream rng(2, 0);
  const std::vector<Particle> out = low_variance_resample(in, rng);
  int positive = 0;
  for (const Particle& p : out) positive += p.x_m > 0 ? 1 : 0;
  EXPECT_EQ(positive, 75);  // systematic resampling: exact up to one
  EXPECT_NEAR(effective_sample_size(out), 100.0, 1e-9);
  const ClusterEstimate c = best_cluster(in, 1.5, 1.0, ClusterParams());
  EXPECT_NEAR(c.pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(c.weight_fraction, 0.75, 1e-12);
  EXPECT_NEAR(c.spread_m, 0.0, 1e-12);
}

// n particles of weight 1 around (x, y) on a +-0.1 m square grid, heading h.
void add_mode(std::vector<Particle>* set, double x, double y, double h, int n) {
  for (int i = 0; i < n; ++i) {
    const double fx = (i % 2 == 0 ? -0.1 : 0.1) * (1 + i % 3) / 3.0;
    const double fy = ((i / 2) % 2 == 0 ? -0.1 : 0.1) * (1 + i % 5) / 5.0;
    set->push_back({x + fx, y + fy, h, 1.0});
  }
}

TEST(ParticleSet, BestClusterWeighsClustersNotGridCells) {
  // A 60-particle cloud centred on a grid corner (cells of 0.5 m from
  // (-1.5, -1.0)) is split over four cells of ~15; a compact stray of 25
  // sits inside one cell. The heaviest cell is the stray's, the heaviest
  // cluster the cloud's.
  std::vector<Particle> set;
  add_mode(&set, -0.5, -0.5, 0.2, 60);
  add_mode(&set, 0.75, 0.25, 0.2, 25);
  const ClusterEstimate c = best_cluster(set, 1.5, 1.0, ClusterParams());
  EXPECT_NEAR(c.pose.x_m, -0.5, 0.02);
  EXPECT_NEAR(c.pose.y_m, -0.5, 0.02);
  EXPECT_NEAR(c.weight_fraction, 60.0 / 85.0, 1e-9);
  ClusterParams one_cell;
  one_cell.candidate_cells = 1;  // the heaviest cell alone: the stray wins
  EXPECT_NEAR(best_cluster(set, 1.5, 1.0, one_cell).pose.x_m, 0.75, 0.02);
}

TEST(ParticleSet, BestClusterKeepsTheTrackedModeUnlessARivalOutweighsItSwitchRatioTimes) {
  const Pose2D tracked{-0.75, -0.25, 0.2};
  auto chosen_x = [&](int rival_n, const Pose2D* track) {
    std::vector<Particle> set;
    add_mode(&set, tracked.x_m, tracked.y_m, tracked.heading_rad, 40);
    add_mode(&set, 0.75, 0.25, 0.2, rival_n);
    return best_cluster(set, 1.5, 1.0, ClusterParams(), track).pose.x_m;
  };
  EXPECT_NEAR(chosen_x(60, nullptr), 0.75, 0.02);    // untracked: the heavier
  EXPECT_NEAR(chosen_x(60, &tracked), -0.75, 0.02);  // 60 < 2 x 40: kept
  EXPECT_NEAR(chosen_x(90, &tracked), 0.75, 0.02);   // 90 > 2 x 40: switched
}

TEST(MclLocaliser, ALikelihoodDipWithinTheKidnapDeadBandResetsNothing) {
  const TeamLandmarks lm = make_team_landmarks(FieldModel(), true);
  const Vec2 rel = lm.beacons_m[0];  // from a robot at the origin facing +x
  auto replaced_after_dip = [&](double kidnap_ratio) {
    MclParams p;
    p.kidnap_ratio = kidnap_ratio;
    MclLocaliser mcl(lm, p, RngStream(5, RngEntity::kRobotBase, 1));
    mcl.reset({0.0, 0.0, 0.0});
    LandmarkObservations obs;
    obs.beacons.push_back({0, rel.norm(), rel.angle_rad(), 900.0});
    for (int f = 0; f < 50; ++f) {
      mcl.odometry(0, 0, 0);
      mcl.observe(obs);
    }
    // One sighting 1.5 sigma long: worse than usual, no sign of a kidnap.
    obs.beacons[0].distance_m += 1.5 * (p.beacon_distance_frac * rel.norm() + p.beacon_distance_min_m);
    mcl.odometry(0, 0, 0);
    mcl.observe(obs);
    return mcl.last_reset_fraction();
  };
  EXPECT_EQ(replaced_after_dip(0.5), 0.0);
  EXPECT_GT(replaced_after_dip(1.0), 0.0);  // the plain ratio test resets on it
}

TEST(MclLocaliser, AGoalAloneNeverResetsParticlesUnlessAskedToAndABeaconDoes) {
  const TeamLandmarks lm = make_team_landmarks(FieldModel(), true);
  // A goal bearing the cloud cannot explain (the robot faces away from it):
  // the likelihood is poor, so resetting wants to replace particles.
  LandmarkObservations goal_only;
  goal_only.goals.push_back({TeamGoal::kTarget, 0.5, kPi, 900.0, 0, 0, ImageEdge::kNone});
  auto replaced_after = [&](bool reset_from_goals, const LandmarkObservations& obs) {
    MclParams p;
    p.reset_from_goals = reset_from_goals;
    MclLocaliser mcl(lm, p, RngStream(3, RngEntity::kRobotBase, 1));
    mcl.reset({0.0, 0.0, 0.0});
    mcl.observe(obs);
    return mcl.last_reset_fraction();
  };
  EXPECT_EQ(replaced_after(false, goal_only), 0.0);
  EXPECT_GT(replaced_after(true, goal_only), 0.0);
  // A beacon the cloud cannot explain does reset (drawn from its circle).
  LandmarkObservations beacon_only;
  beacon_only.beacons.push_back({0, 0.4, kPi, 900.0});
  EXPECT_GT(replaced_after(false, beacon_only), 0.0);
}

}  // namespace
}  // namespace legged::robot::localisation
