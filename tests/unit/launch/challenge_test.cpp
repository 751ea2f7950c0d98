// The challenge harness (launch/eval/challenge_*): the setups obey the
// rules for every seed, trials are deterministic, and the command refuses
// bad input with "error: ..." and exit 2.
#include <gtest/gtest.h>

#include "common/cli/cli_support.h"
#include "launch/eval/challenge_command.h"
#include "launch/eval/challenge_eval.h"
#include "launch/eval/challenge_setup.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::launch::eval {
namespace {

TEST(ChallengeSetup, StrikerBallIsBetweenTheStrikerAndTheGoalInTheFrontHalf) {
  const FieldModel field;
  const Vec2 goal = field.goal_centre_m(GoalColour::kYellow);
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const ChallengeLayout l = draw_challenge_setup(ChallengeKind::kStriker, field, seed);
    ASSERT_EQ(l.players.size(), 1u);
    EXPECT_TRUE(l.obstacles.empty());
    const Pose2D p = l.players[0].pose;
    EXPECT_LT(p.x_m, 0.0) << seed;
    EXPECT_GT(l.ball_m.x, 0.0) << seed;
    EXPECT_TRUE(ball_between(p.position(), l.ball_m, goal)) << seed;
    EXPECT_TRUE(field.inside_field(p.position()));
    EXPECT_LE(std::abs(p.heading_rad), kFacingSpreadRad + 1e-9);
  }
}

TEST(ChallengeSetup, DifferentSeedsGiveDifferentSetupsAndTheSameSeedTheSame) {
  const FieldModel field;
  const ChallengeLayout a = draw_challenge_setup(ChallengeKind::kStriker, field, 5);
  const ChallengeLayout b = draw_challenge_setup(ChallengeKind::kStriker, field, 5);
  const ChallengeLayout c = draw_challenge_setup(ChallengeKind::kStriker, field, 6);
  EXPECT_EQ(a.ball_m.x, b.ball_m.x);
  EXPECT_EQ(a.players[0].pose.y_m, b.players[0].pose.y_m);
  EXPECT_NE(a.ball_m.x, c.ball_m.x);
}

TEST(ChallengeSetup, CollaborationRobotsInTheirHalvesBallNearerThePasser) {
  const FieldModel field;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    const ChallengeLayout l = draw_challenge_setup(ChallengeKind::kCollaboration, field, seed);
    ASSERT_EQ(l.players.size(), 2u);
    const Vec2 passer = l.players[0].pose.position(), shooter = l.players[1].pose.position();
    EXPECT_LT(passer.x, 0.0);
    EXPECT_GT(shooter.x, 0.0);
    EXPECT_LT(l.ball_m.x, 0.0);
    EXPECT_LT((l.ball_m - passer).norm(), (l.ball_m - shooter).norm()) << seed;
  }
}

TEST(ChallengeSetup, ObstaclesStandOnTheHalfwayAndPenaltyLinesOneRedOneBlue) {
  const FieldModel field;
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    const ChallengeLayout l = draw_challenge_setup(ChallengeKind::kObstacles, field, seed);
    ASSERT_EQ(l.obstacles.size(), 2u);
    EXPECT_EQ(l.obstacles[0].pose.x_m, 0.0);
    EXPECT_EQ(RobotId::from_wire(l.obstacles[0].wire_id)->team, TeamColour::kRed);
    EXPECT_NEAR(l.obstacles[1].pose.x_m, field.half_length_m() - field.def().penalty_depth_m, 1e-9);
    EXPECT_EQ(RobotId::from_wire(l.obstacles[1].wire_id)->team, TeamColour::kBlue);
    EXPECT_GT(l.ball_m.x, l.obstacles[1].pose.x_m) << seed;  // both between the striker and the ball
    EXPECT_LT(l.players[0].pose.x_m, l.obstacles[0].pose.x_m) << seed;
  }
}

TEST(ChallengeEval, ContactIsTouchingBodiesNotNearOnes) {
  const BodyDef body;  // 0.24 m long, 0.12 m wide
  // Nose to tail along x: touching at one body length plus the skins.
  EXPECT_NEAR(body_gap_m({0.0, 0.0, 0.0}, {0.26, 0.0, 0.0}, body), 0.02, 1e-9);
  EXPECT_TRUE(bodies_in_contact({0.0, 0.0, 0.0}, {0.26, 0.0, 0.0}, body));
  EXPECT_FALSE(bodies_in_contact({0.0, 0.0, 0.0}, {0.275, 0.0, 0.0}, body));
  // Side by side: one body width.
  EXPECT_TRUE(bodies_in_contact({0.0, 0.0, 0.0}, {0.0, 0.14, 0.0}, body));
  EXPECT_FALSE(bodies_in_contact({0.0, 0.0, 0.0}, {0.0, 0.16, 0.0}, body));
  // Nose into a flank: half length plus half width.
  EXPECT_TRUE(bodies_in_contact({0.0, 0.0, 0.0}, {0.20, 0.0, kPi / 2.0}, body));
  EXPECT_FALSE(bodies_in_contact({0.0, 0.0, 0.0}, {0.22, 0.0, kPi / 2.0}, body));
}

TEST(ChallengeEval, BallGapIsTheDistanceFromTheBodysRectangleToTheBall) {
  const BodyDef body;                // 0.24 m long, 0.12 m wide
  const double r = 0.085 / 2.0;      // the ball's radius
  // Ahead of the nose, beside the flank, off a corner; turned; inside.
  EXPECT_NEAR(ball_gap_m({0.0, 0.0, 0.0}, {0.12 + r + 0.01, 0.0}, r, body), 0.01, 1e-9);
  EXPECT_NEAR(ball_gap_m({0.0, 0.0, 0.0}, {0.0, -(0.06 + r)}, r, body), 0.0, 1e-9);
  EXPECT_NEAR(ball_gap_m({0.0, 0.0, 0.0}, {0.12 + 0.03, 0.06 + 0.04}, r, body), 0.05 - r, 1e-9);
  EXPECT_NEAR(ball_gap_m({1.0, 1.0, kPi / 2.0}, {1.0, 1.0 + 0.12 + r + 0.02}, r, body), 0.02, 1e-9);
  EXPECT_LT(ball_gap_m({0.0, 0.0, 0.0}, {0.05, 0.0}, r, body), -r);
}

TEST(ChallengeEval, APassIsTheShootersTouchOfABallThatCameAcrossTheHalfwayLine) {
  const BodyDef body;
  const double r = 0.085 / 2.0;
  const Pose2D passer{-0.8, 0.0, 0.0};
  const Pose2D shooter{0.6, 0.0, kPi};  // facing the ball coming from -x
  const double touch_x = 0.6 - 0.12 - r;
  // The ball rolls from the passer's half to the shooter's chest.
  PassWatch watch(r, body, {-0.5, 0.0});
  for (double x = -0.5; x < touch_x - kContactGapM - 0.005; x += 0.02) {
    watch.observe({x, 0.0}, passer, shooter);
    EXPECT_FALSE(watch.passed()) << x;
  }
  watch.observe({touch_x, 0.0}, passer, shooter);
  EXPECT_TRUE(watch.passed());
  // The passer touching it afterwards undoes the pass.
  watch.observe({-0.8 + 0.12 + r, 0.0}, passer, shooter);
  EXPECT_FALSE(watch.passed());

  // A ball that starts in the shooter's half was never passed.
  PassWatch no_crossing(r, body, {0.3, 0.0});
  no_crossing.observe({0.3, 0.0}, passer, shooter);
  no_crossing.observe({touch_x, 0.0}, passer, shooter);
  EXPECT_FALSE(no_crossing.passed());
}

TEST(ChallengeEval, TheSameSeedGivesTheSameTrial) {
  ChallengeSetup setup;
  setup.robot_distance = robot::testing::committed_robot_distance();
  setup.team.behaviour.kind = BehaviourKind::kSeed;
  setup.seed = 42;
  setup.time_limit_s = 8.0;
  const ChallengeOutcome a = run_challenge(setup);
  const ChallengeOutcome b = run_challenge(setup);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.ball_to_goal_m, b.ball_to_goal_m);
  EXPECT_EQ(a.skills, b.skills);
  EXPECT_FALSE(a.skills.empty());
  for (const auto& [skill, ticks] : a.skills) EXPECT_EQ(skill.rfind("challenge.", 0), 0u) << skill;
}

int run_with(ChallengeOptions o, std::string* err) {
  ::testing::internal::CaptureStderr();
  const int code = run_challenge_command(o);
  *err = ::testing::internal::GetCapturedStderr();
  return code;
}

TEST(ChallengeCommand, UnknownChallengeIsRefused) {
  ChallengeOptions o;
  o.challenge = "penalty";
  std::string err;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: challenge: 'penalty' is not striker, collaboration or obstacles", 0), 0u) << err;
}

TEST(ChallengeCommand, UnknownTeamIsRefused) {
  ChallengeOptions o;
  o.challenge = "striker";
  o.team = "nosuchteam";
  std::string err;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: challenge: --team: ", 0), 0u) << err;
}

TEST(ChallengeCommand, BadTrialsAndTimeLimitAreRefused) {
  ChallengeOptions o;
  o.challenge = "striker";
  o.trials = 0;
  std::string err;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: challenge: --trials: ", 0), 0u) << err;
  o.trials = 1;
  o.time_limit_s = -1.0;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: challenge: --time-limit: ", 0), 0u) << err;
}

}  // namespace
}  // namespace legged::launch::eval
