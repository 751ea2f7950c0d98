// RefereeCore: the game's states, clock, goals, half time, the end and robot
// activity, driven by synthetic TruthViews one tick at a time.
#include "referee/rules/referee_core.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "common/field/kickoff.h"
#include "referee/rules/result_summary.h"

namespace legged::referee {
namespace {

RulesDef short_rules() {
  RulesDef r;
  r.half_s = 2.0;   // 50 ticks
  r.ready_s = 0.4;  // 10 ticks
  r.set_s = 0.2;    // 5 ticks
  r.half_time_s = 0.0;
  r.goal_celebration_s = 0.2;  // 5 ticks
  r.inactive_after_ticks = 5;
  return r;
}

// Drives a core tick by tick with a truth the test edits between steps.
class Match {
 public:
  explicit Match(const RulesDef& rules) : core_(rules, field_, "unsw", "cmu") {}

  RefereeStep step() {
    truth_.tick = next_tick_++;
    RefereeStep s = core_.step(truth_);
    for (const GameEvent& e : s.events) EXPECT_EQ(e.tick, truth_.tick) << referee_event_type_name(e.type);
    return s;
  }
  // Steps until the state is `want` (at most `limit` steps); returns that step.
  RefereeStep step_until(PlayState want, int limit = 10000) {
    for (int i = 0; i < limit; ++i) {
      RefereeStep s = step();
      if (s.state.state == want) return s;
    }
    ADD_FAILURE() << "never reached " << play_state_name(want);
    return {};
  }
  TruthView& truth() { return truth_; }
  RefereeCore& core() { return core_; }
  const FieldModel& field() const { return field_; }

 private:
  FieldModel field_;
  RefereeCore core_;
  TruthView truth_;
  int64_t next_tick_ = 0;
};

bool has_event(const RefereeStep& s, RefereeEventType type) {
  return std::any_of(s.events.begin(), s.events.end(), [&](const GameEvent& e) { return e.type == type; });
}
int count_kind(const RefereeStep& s, ControlKind k) {
  return static_cast<int>(
      std::count_if(s.controls.begin(), s.controls.end(), [&](const ControlRequest& c) { return c.kind == k; }));
}

TEST(RefereeCore, InitialGoesToReadyAtOnceThenSetThenPlayingInExactTicks) {
  RulesDef r = short_rules();
  r.ready_s = 2.0;  // 50 ticks
  r.set_s = 1.0;    // 25 ticks
  Match m(r);
  EXPECT_EQ(m.core().state().state, PlayState::kInitial);
  for (int t = 0; t < 50; ++t) EXPECT_EQ(m.step().state.state, PlayState::kReady) << "tick " << t;
  for (int t = 50; t < 75; ++t) EXPECT_EQ(m.step().state.state, PlayState::kSet) << "tick " << t;
  const RefereeStep playing = m.step();
  EXPECT_EQ(playing.state.state, PlayState::kPlaying);
  EXPECT_EQ(playing.state.tick, 75);
  EXPECT_DOUBLE_EQ(playing.state.half_remaining_s, 2.0);
}

TEST(RefereeCore, FirstStepPlacesEveryRobotAndTheBallAndAnnouncesRedsKickoff) {
  Match m(short_rules());
  const RefereeStep s = m.step();
  EXPECT_EQ(s.state.teams[0].name, "unsw");
  EXPECT_EQ(s.state.teams[1].name, "cmu");
  EXPECT_TRUE(s.state.teams[0].attacks_yellow);
  EXPECT_FALSE(s.state.teams[1].attacks_yellow);
  EXPECT_EQ(count_kind(s, ControlKind::kPlaceRobot), 6);
  EXPECT_EQ(count_kind(s, ControlKind::kPlaceBall), 1);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].type, RefereeEventType::kKickoff);
  EXPECT_EQ(s.events[0].team, TeamColour::kRed);
  EXPECT_EQ(s.state.last_control_seq, 7u);
}

TEST(RefereeCore, TwoSecondHalvesGiveFiftyPlayingTicksEachAndEndOnce) {
  Match m(short_rules());
  std::array<int, 3> playing_by_half{};
  int ends = 0, finished_events = 0;
  for (int i = 0; i < 400; ++i) {
    const RefereeStep s = m.step();
    if (s.state.state == PlayState::kPlaying) ++playing_by_half[s.state.half];
    ends += count_kind(s, ControlKind::kEnd);
    finished_events += has_event(s, RefereeEventType::kFinished) ? 1 : 0;
  }
  EXPECT_EQ(playing_by_half[1], 50);
  EXPECT_EQ(playing_by_half[2], 50);
  EXPECT_TRUE(m.core().finished());
  EXPECT_EQ(m.core().playing_ticks(), 100);
  EXPECT_EQ(ends, 1);
  EXPECT_EQ(finished_events, 1);
}

TEST(RefereeCore, ClockCountsDownOneTickPerPlayingStep) {
  Match m(short_rules());
  RefereeStep s = m.step_until(PlayState::kPlaying);
  EXPECT_DOUBLE_EQ(s.state.half_remaining_s, 2.0);
  s = m.step();
  EXPECT_NEAR(s.state.half_remaining_s, 1.96, 1e-12);
  for (int i = 0; i < 48; ++i) s = m.step();
  EXPECT_EQ(s.state.state, PlayState::kPlaying);
  EXPECT_NEAR(s.state.half_remaining_s, 0.04, 1e-12);
  s = m.step();
  EXPECT_TRUE(has_event(s, RefereeEventType::kHalfTime));
  EXPECT_EQ(s.state.half, 2);
}

TEST(RefereeCore, GoalInYellowInFirstHalfScoresForRedAndBlueKicksOffAfterReplacing) {
  Match m(short_rules());
  m.step_until(PlayState::kPlaying);
  m.step();
  m.truth().ball_in_goal = GoalColour::kYellow;
  const RefereeStep goal = m.step();
  EXPECT_EQ(goal.state.teams[0].score, 1);
  EXPECT_EQ(goal.state.teams[1].score, 0);
  EXPECT_EQ(goal.state.kickoff_team, TeamColour::kBlue);
  ASSERT_TRUE(has_event(goal, RefereeEventType::kGoal));
  EXPECT_EQ(goal.events[0].team, TeamColour::kRed);
  EXPECT_FALSE(goal.events[0].detail.empty());
  // Celebration: PLAYING with the clock stopped, the ball still in the goal counts once.
  EXPECT_EQ(goal.state.state, PlayState::kPlaying);
  EXPECT_FALSE(m.core().clock_running());
  const double frozen_s = goal.state.half_remaining_s;
  for (int i = 1; i < 5; ++i) {
    const RefereeStep s = m.step();
    EXPECT_EQ(s.state.state, PlayState::kPlaying);
    EXPECT_EQ(s.state.half_remaining_s, frozen_s);
    EXPECT_EQ(s.state.teams[0].score, 1);
  }
  const RefereeStep ready = m.step();
  EXPECT_EQ(ready.state.state, PlayState::kReady);
  EXPECT_EQ(ready.state.half_remaining_s, frozen_s);
  EXPECT_EQ(count_kind(ready, ControlKind::kPlaceRobot), 6);
  EXPECT_EQ(count_kind(ready, ControlKind::kPlaceBall), 1);
  std::set<int> placed;
  for (const ControlRequest& c : ready.controls) {
    if (c.kind == ControlKind::kPlaceBall) {
      EXPECT_EQ(c.pose.x_m, 0.0);
      EXPECT_EQ(c.pose.y_m, 0.0);
    } else {
      placed.insert(c.robot_wire_id);
      const RobotId id = *RobotId::from_wire(c.robot_wire_id);
      const Pose2D want = kickoff_pose(m.field(), id, id.team == TeamColour::kRed, id.team == TeamColour::kBlue);
      EXPECT_EQ(c.pose.x_m, want.x_m) << id.name();
      EXPECT_EQ(c.pose.y_m, want.y_m) << id.name();
    }
  }
  EXPECT_EQ(placed, (std::set<int>{0, 1, 2, 3, 4, 5}));
  ASSERT_TRUE(has_event(ready, RefereeEventType::kKickoff));
  EXPECT_EQ(ready.events.back().team, TeamColour::kBlue);
}

TEST(RefereeCore, GoalInBlueGoalScoresForBlueInFirstHalf) {
  Match m(short_rules());
  m.step_until(PlayState::kPlaying);
  m.truth().ball_in_goal = GoalColour::kBlue;
  const RefereeStep s = m.step();
  EXPECT_EQ(s.state.teams[1].score, 1);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kRed);
}

TEST(RefereeCore, GoalWhileNotPlayingDoesNotCount) {
  Match m(short_rules());
  m.truth().ball_in_goal = GoalColour::kYellow;
  m.step_until(PlayState::kSet);  // READY and SET with the ball in the goal
  m.step_until(PlayState::kPlaying);
  EXPECT_EQ(m.core().state().teams[0].score, 0);
  EXPECT_EQ(m.core().state().teams[1].score, 0);
  const std::vector<GameEvent>& ev = m.core().events();
  EXPECT_EQ(std::count_if(ev.begin(), ev.end(), [](const GameEvent& e) { return e.type == RefereeEventType::kGoal; }), 0);
}

TEST(RefereeCore, GoalOnTheLastTickCountsAndTheHalfEnds) {
  Match m(short_rules());
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 49; ++i) m.step();
  m.truth().ball_in_goal = GoalColour::kYellow;
  const RefereeStep s = m.step();
  EXPECT_EQ(s.state.teams[0].score, 1);
  EXPECT_TRUE(has_event(s, RefereeEventType::kGoal));
  EXPECT_TRUE(has_event(s, RefereeEventType::kHalfTime));
  EXPECT_EQ(s.state.half, 2);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kBlue);  // second-half kick-off, not the conceding team
}

TEST(RefereeCore, EndsSwitchAtHalfTimeAndBlueKicksOffTheSecondHalf) {
  Match m(short_rules());
  m.step_until(PlayState::kPlaying);
  RefereeStep s;
  do {
    s = m.step();
  } while (s.state.half == 1);
  EXPECT_TRUE(has_event(s, RefereeEventType::kHalfTime));
  EXPECT_TRUE(has_event(s, RefereeEventType::kSecondHalf));
  EXPECT_EQ(s.state.state, PlayState::kReady);
  EXPECT_FALSE(s.state.teams[0].attacks_yellow);
  EXPECT_TRUE(s.state.teams[1].attacks_yellow);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kBlue);
  EXPECT_DOUBLE_EQ(s.state.half_remaining_s, 2.0);
  // Red now defends the yellow goal: its goalie stands at +x.
  for (const ControlRequest& c : s.controls) {
    if (c.kind == ControlKind::kPlaceRobot && c.robot_wire_id == 0) {
      EXPECT_GT(c.pose.x_m, 1.0);
    }
  }
  // A goal in the yellow goal now counts for blue.
  m.step_until(PlayState::kPlaying);
  m.truth().ball_in_goal = GoalColour::kYellow;
  s = m.step();
  EXPECT_EQ(s.state.teams[1].score, 1);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kRed);
}

TEST(RefereeCore, EndsStayWhenSwitchingIsOff) {
  RulesDef r = short_rules();
  r.switch_ends_at_half = false;
  Match m(r);
  m.step_until(PlayState::kPlaying);
  RefereeStep s;
  do {
    s = m.step();
  } while (s.state.half == 1);
  EXPECT_TRUE(s.state.teams[0].attacks_yellow);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kBlue);
}

TEST(RefereeCore, HalfTimeBreakShowsInitialForItsTicks) {
  RulesDef r = short_rules();
  r.half_time_s = 0.2;  // 5 ticks
  Match m(r);
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 49; ++i) m.step();
  RefereeStep s = m.step();
  ASSERT_TRUE(has_event(s, RefereeEventType::kHalfTime));
  EXPECT_EQ(s.state.state, PlayState::kInitial);
  EXPECT_TRUE(s.controls.empty());
  for (int i = 1; i < 5; ++i) EXPECT_EQ(m.step().state.state, PlayState::kInitial);
  s = m.step();
  EXPECT_EQ(s.state.state, PlayState::kReady);
  EXPECT_TRUE(has_event(s, RefereeEventType::kSecondHalf));
  EXPECT_EQ(count_kind(s, ControlKind::kPlaceRobot), 6);
}

TEST(RefereeCore, RobotInactiveAfterNMissedAnswersAndActiveWhenItAnswersAgain) {
  Match m(short_rules());  // inactive after 5
  m.truth().robots[4].answered = false;
  for (int i = 0; i < 4; ++i) {
    const RefereeStep s = m.step();
    EXPECT_TRUE(s.state.teams[1].active[1]);
    EXPECT_FALSE(has_event(s, RefereeEventType::kRobotInactive));
  }
  RefereeStep s = m.step();
  EXPECT_FALSE(s.state.teams[1].active[1]);
  ASSERT_TRUE(has_event(s, RefereeEventType::kRobotInactive));
  const GameEvent& e = s.events.back();
  EXPECT_EQ(e.robots, std::vector<int>{4});
  EXPECT_EQ(e.team, TeamColour::kBlue);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(has_event(m.step(), RefereeEventType::kRobotInactive)) << "reported twice";
  m.truth().robots[4].answered = true;
  s = m.step();
  EXPECT_TRUE(s.state.teams[1].active[1]);
  ASSERT_TRUE(has_event(s, RefereeEventType::kRobotActive));
  EXPECT_EQ(s.events.back().robots, std::vector<int>{4});
  for (int t = 0; t < 2; ++t) {
    for (int p = 0; p < 3; ++p) EXPECT_FALSE(s.state.teams[t].penalized[p]);
  }
}

TEST(RefereeCore, MissesMustBeConsecutiveToMakeARobotInactive) {
  Match m(short_rules());
  for (int i = 0; i < 20; ++i) {
    m.truth().robots[0].answered = (i % 4 == 3);  // three misses, one answer
    EXPECT_TRUE(m.step().state.teams[0].active[0]);
  }
}

TEST(RefereeCore, RevisionHoldsWhenOnlyTheTickChangesAndRisesOnChanges) {
  Match m(short_rules());
  const RefereeStep first = m.step();  // INITIAL -> READY
  EXPECT_GT(first.state.revision, 0u);
  uint32_t rev = first.state.revision;
  for (int i = 1; i < 10; ++i) {  // the rest of READY
    const RefereeStep s = m.step();
    ASSERT_EQ(s.state.state, PlayState::kReady);
    EXPECT_EQ(s.state.revision, rev);
  }
  const RefereeStep set = m.step();
  ASSERT_EQ(set.state.state, PlayState::kSet);
  EXPECT_EQ(set.state.revision, rev + 1);
  rev = set.state.revision;
  for (int i = 1; i < 5; ++i) EXPECT_EQ(m.step().state.revision, rev);
  // PLAYING: the clock changes every tick, so does the revision.
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.step().state.revision, ++rev);
  // An inactive robot is a change outside the clock too.
  m.step_until(PlayState::kFinished);
  rev = m.core().state().revision;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(m.step().state.revision, rev);
  m.truth().robots[2].answered = false;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.step().state.revision, rev);
}

TEST(RefereeCore, ManualStartWaitsInInitialUntilStarted) {
  RulesDef r = short_rules();
  r.auto_start = false;
  Match m(r);
  for (int i = 0; i < 10; ++i) {
    const RefereeStep s = m.step();
    EXPECT_EQ(s.state.state, PlayState::kInitial);
    EXPECT_TRUE(s.controls.empty());
  }
  m.core().start();
  const RefereeStep s = m.step();
  EXPECT_EQ(s.state.state, PlayState::kReady);
  EXPECT_EQ(count_kind(s, ControlKind::kPlaceRobot), 6);
}

TEST(RefereeCore, ZeroReadyAndSetGoStraightToPlaying) {
  RulesDef r = short_rules();
  r.ready_s = 0.0;
  r.set_s = 0.0;
  Match m(r);
  const RefereeStep s = m.step();
  EXPECT_EQ(s.state.state, PlayState::kPlaying);
  EXPECT_EQ(count_kind(s, ControlKind::kPlaceRobot), 6);
}

TEST(RefereeCore, SummaryCarriesNamesScoreTicksAndEvents) {
  Match m(short_rules());
  m.step_until(PlayState::kPlaying);
  m.truth().ball_in_goal = GoalColour::kBlue;
  m.step();
  m.truth().ball_in_goal.reset();
  m.step_until(PlayState::kFinished);
  const MatchSummary sum = summarize(m.core());
  EXPECT_EQ(sum.home, "unsw");
  EXPECT_EQ(sum.away, "cmu");
  EXPECT_EQ(sum.score_home, 0);
  EXPECT_EQ(sum.score_away, 1);
  EXPECT_EQ(sum.ticks, m.core().ticks_stepped());
  EXPECT_NEAR(sum.sim_s, static_cast<double>(sum.ticks) * kTickS, 1e-9);
  ASSERT_FALSE(sum.events.empty());
  EXPECT_EQ(sum.events.front().type, RefereeEventType::kKickoff);
  EXPECT_EQ(sum.events.back().type, RefereeEventType::kFinished);
}

}  // namespace
}  // namespace legged::referee
