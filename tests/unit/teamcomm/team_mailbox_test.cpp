// The team message delivery policy: the send rule, what accept() refuses,
// what deliver() hands on for a tick, and whom missing() says to wait for.
#include <gtest/gtest.h>

#include <limits>

#include "teamcomm/team_mailbox.h"

namespace legged::teamcomm {
namespace {

constexpr RobotId kRed1{TeamColour::kRed, 1};
constexpr RobotId kRed2{TeamColour::kRed, 2};
constexpr RobotId kRed3{TeamColour::kRed, 3};
constexpr std::array<bool, 3> kAllActive{{true, true, true}};

TeamReport report(RobotId from, int64_t tick) {
  TeamReport r;
  r.sender = from;
  r.tick = tick;
  r.pose = {0.5, -0.3, 1.0};
  r.pose_confidence = 600;
  r.ball_known = true;
  r.ball_m = {1.0, 0.2};
  r.ball_confidence = 800;
  r.ball_age_s = 0.2;
  return r;
}

TeamMailbox red1_mailbox() { return TeamMailbox(kRed1, MailboxPolicy::from(TeamcommDef{}, FieldModel())); }

TEST(SendRule, EachPlayerSendsEveryNthTickStaggeredByPlayer) {
  std::vector<int64_t> player2;
  for (int64_t t = 0; t < 16; ++t) {
    if (is_send_tick(t, 2, 5)) player2.push_back(t);
  }
  EXPECT_EQ(player2, (std::vector<int64_t>{3, 8, 13}));
  EXPECT_TRUE(is_send_tick(4, 1, 5));
  EXPECT_TRUE(is_send_tick(2, 3, 5));
  EXPECT_FALSE(is_send_tick(-1, 1, 5));
  for (int64_t t = 0; t < 10; ++t) EXPECT_TRUE(is_send_tick(t, 2, 1));
}

TEST(SendRule, LastSendTickBeforeIsStrictlyEarlier) {
  EXPECT_EQ(last_send_tick_before(0, 1, 5), -1);
  EXPECT_EQ(last_send_tick_before(4, 1, 5), -1);
  EXPECT_EQ(last_send_tick_before(5, 1, 5), 4);
  EXPECT_EQ(last_send_tick_before(9, 1, 5), 4);
  EXPECT_EQ(last_send_tick_before(10, 1, 5), 9);
  EXPECT_EQ(last_send_tick_before(3, 3, 5), 2);
  for (int64_t t = 1; t < 40; ++t) {
    const int64_t s = last_send_tick_before(t, 2, 5);
    if (s < 0) continue;
    EXPECT_LT(s, t);
    EXPECT_TRUE(is_send_tick(s, 2, 5));
    for (int64_t u = s + 1; u < t; ++u) EXPECT_FALSE(is_send_tick(u, 2, 5));
  }
}

TEST(SendRule, ARobotThatSkippedItsSendTickSendsAtItsNextCycle) {
  EXPECT_TRUE(should_send(3, 4, 1, 5));   // 4 is player 1's send tick
  EXPECT_FALSE(should_send(4, 5, 1, 5));
  EXPECT_TRUE(should_send(2, 6, 1, 5));   // frames 3..5 skipped, 4 was due
  EXPECT_FALSE(should_send(-1, 3, 1, 5));
  EXPECT_TRUE(should_send(-1, 0, 5, 5));
}

TEST(Accept, TakesAWellFormedTeammateReport) {
  TeamMailbox box = red1_mailbox();
  Refusal why = Refusal::kOutOfRange;
  EXPECT_TRUE(box.accept(report(kRed2, 3), &why));
  EXPECT_EQ(why, Refusal::kNone);
}

TEST(Accept, RefusesTheOtherTeamAndItselfAndBadPlayers) {
  TeamMailbox box = red1_mailbox();
  Refusal why = Refusal::kNone;
  EXPECT_FALSE(box.accept(report({TeamColour::kBlue, 2}, 3), &why));
  EXPECT_EQ(why, Refusal::kOtherTeam);
  EXPECT_FALSE(box.accept(report(kRed1, 4), &why));
  EXPECT_EQ(why, Refusal::kFromSelf);
  EXPECT_FALSE(box.accept(report({TeamColour::kRed, 0}, 3), &why));
  EXPECT_EQ(why, Refusal::kBadPlayer);
  EXPECT_FALSE(box.accept(report({TeamColour::kRed, 4}, 3), &why));
  EXPECT_EQ(why, Refusal::kBadPlayer);
  EXPECT_TRUE(box.deliver(100).empty());
}

TEST(Accept, RefusesNonFiniteFields) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<TeamReport> bad(6, report(kRed2, 3));
  bad[0].pose.x_m = nan;
  bad[1].pose.heading_rad = inf;
  bad[2].pose_confidence = nan;
  bad[3].ball_m.y = -inf;
  bad[4].ball_confidence = nan;
  bad[5].ball_age_s = inf;
  for (const TeamReport& r : bad) {
    TeamMailbox box = red1_mailbox();
    Refusal why = Refusal::kNone;
    EXPECT_FALSE(box.accept(r, &why));
    EXPECT_EQ(why, Refusal::kNotFinite);
  }
}

TEST(Accept, RefusesOutOfRangeFields) {
  std::vector<TeamReport> bad(8, report(kRed2, 3));
  bad[0].pose_confidence = 1000.5;
  bad[1].ball_confidence = -1;
  bad[2].pose.x_m = 2.6;          // the field is 3 m long: far outside is beyond 1.5 + 1 m
  bad[3].pose.y_m = -2.1;
  bad[4].ball_m.x = 40;
  bad[5].ball_age_s = -0.1;
  bad[6].role = static_cast<Role>(7);
  bad[7].tick = -3;
  for (const TeamReport& r : bad) {
    TeamMailbox box = red1_mailbox();
    Refusal why = Refusal::kNone;
    EXPECT_FALSE(box.accept(r, &why));
    EXPECT_EQ(why, Refusal::kOutOfRange);
  }
  // A ball the sender does not know may carry any finite position.
  TeamReport unknown_ball = report(kRed2, 3);
  unknown_ball.ball_known = false;
  unknown_ball.ball_m.x = 40;
  TeamMailbox box = red1_mailbox();
  EXPECT_TRUE(box.accept(unknown_ball));
  // Just outside the field (inside the margin) is a robot being placed, not nonsense.
  TeamReport outside = report(kRed3, 2);
  outside.pose.x_m = -2.0;
  EXPECT_TRUE(box.accept(outside));
}

TEST(Accept, RefusesAReportNotNewerThanTheOneHeld) {
  TeamMailbox box = red1_mailbox();
  ASSERT_TRUE(box.accept(report(kRed2, 8)));
  Refusal why = Refusal::kNone;
  EXPECT_FALSE(box.accept(report(kRed2, 3), &why));
  EXPECT_EQ(why, Refusal::kNotNewer);
  EXPECT_FALSE(box.accept(report(kRed2, 8), &why));
  EXPECT_EQ(why, Refusal::kNotNewer);
  EXPECT_TRUE(box.accept(report(kRed3, 7)));  // held per teammate
  EXPECT_TRUE(box.accept(report(kRed2, 13)));
}

TEST(Deliver, AReportOfTickTIsUsableFromTPlusOne) {
  TeamMailbox box = red1_mailbox();
  ASSERT_TRUE(box.accept(report(kRed2, 3)));
  EXPECT_TRUE(box.deliver(3).empty());
  const auto at4 = box.deliver(4);
  ASSERT_EQ(at4.size(), 1u);
  EXPECT_EQ(at4[0].tick, 3);
  EXPECT_EQ(at4[0].sender, kRed2);
}

TEST(Deliver, TheNewestReportBeforeTheTickEvenWhenANewerOneIsAlreadyHeld) {
  TeamMailbox box = red1_mailbox();
  ASSERT_TRUE(box.accept(report(kRed2, 3)));
  ASSERT_TRUE(box.accept(report(kRed2, 8)));  // a teammate already a tick ahead
  const auto at8 = box.deliver(8);
  ASSERT_EQ(at8.size(), 1u);
  EXPECT_EQ(at8[0].tick, 3);
  EXPECT_EQ(box.deliver(9).at(0).tick, 8);
}

TEST(Deliver, OneReportPerTeammateOrderedByPlayerAndNoneWhenStale) {
  TeamMailbox box = red1_mailbox();  // stale after 25 ticks
  ASSERT_TRUE(box.accept(report(kRed3, 2)));
  ASSERT_TRUE(box.accept(report(kRed2, 3)));
  ASSERT_TRUE(box.accept(report(kRed3, 7)));
  const auto at10 = box.deliver(10);
  ASSERT_EQ(at10.size(), 2u);
  EXPECT_EQ(at10[0].sender, kRed2);
  EXPECT_EQ(at10[1].sender, kRed3);
  EXPECT_EQ(at10[1].tick, 7);
  EXPECT_EQ(box.deliver(28).size(), 2u);  // 3 is 25 ticks old: still fresh
  const auto at29 = box.deliver(29);
  ASSERT_EQ(at29.size(), 1u);
  EXPECT_EQ(at29[0].sender, kRed3);
  EXPECT_TRUE(box.deliver(33).empty());
}

TEST(Missing, NamesTheTeammatesWhoseDueReportIsNotHeld) {
  TeamMailbox box = red1_mailbox();
  // Player 2 sends at 3, 8, ...; player 3 at 2, 7, ...
  EXPECT_TRUE(box.missing(2, kAllActive).empty());
  EXPECT_EQ(box.missing(3, kAllActive), (std::vector<int>{3}));
  EXPECT_EQ(box.missing(4, kAllActive), (std::vector<int>{2, 3}));
  ASSERT_TRUE(box.accept(report(kRed3, 2)));
  EXPECT_EQ(box.missing(4, kAllActive), (std::vector<int>{2}));
  ASSERT_TRUE(box.accept(report(kRed2, 3)));
  EXPECT_TRUE(box.missing(4, kAllActive).empty());
  EXPECT_EQ(box.missing(8, kAllActive), (std::vector<int>{3}));  // player 3 sent at 7
  EXPECT_EQ(box.missing(9, kAllActive), (std::vector<int>{2, 3}));
}

TEST(Missing, InactiveAndSilentTeammatesAreNotWaitedFor) {
  TeamMailbox box = red1_mailbox();
  EXPECT_EQ(box.missing(9, {{true, false, true}}), (std::vector<int>{3}));
  box.mark_silent(3);
  EXPECT_TRUE(box.silent(3));
  EXPECT_EQ(box.missing(9, kAllActive), (std::vector<int>{2}));
  // Its next report ends the silence: it is waited for again.
  ASSERT_TRUE(box.accept(report(kRed3, 7)));
  EXPECT_FALSE(box.silent(3));
  EXPECT_EQ(box.missing(13, kAllActive), (std::vector<int>{2, 3}));
}

TEST(Missing, AMalformedReportOfATeammateCountsAsComeButIsNotDelivered) {
  TeamMailbox box = red1_mailbox();
  TeamReport lost = report(kRed2, 3);
  lost.pose.x_m = 9.0;  // its localisation is lost: refused, yet red-2 did send
  Refusal why = Refusal::kNone;
  const char* field = nullptr;
  EXPECT_FALSE(box.accept(lost, &why, &field));
  EXPECT_EQ(why, Refusal::kOutOfRange);
  ASSERT_NE(field, nullptr);
  EXPECT_STREQ(field, "pose.x_m");
  EXPECT_EQ(box.missing(4, {{true, true, false}}), std::vector<int>{});
  EXPECT_TRUE(box.deliver(4).empty());
  // A report claiming another team's robot says nothing about our teammates.
  EXPECT_FALSE(box.accept(report({TeamColour::kBlue, 3}, 2)));
  EXPECT_EQ(box.missing(4, kAllActive), (std::vector<int>{3}));
}

}  // namespace
}  // namespace legged::teamcomm
