// The referee journal's records: a WorldTruth and the orders of a tick come
// back field for field; a malformed record is an error, never a wrong tick.
#include "referee/app/referee_journal.h"

#include <gtest/gtest.h>

namespace legged::referee {
namespace {

namespace msg = legged::msg;

msg::WorldTruth sample_truth() {
  msg::WorldTruth t;
  t.tick(1234);
  t.sim_time_s(49.36);
  t.ball_x_m(-0.1234567890123);
  t.ball_y_m(0.75);
  t.ball_vx_mps(1e-300);
  t.ball_vy_mps(-2.5);
  for (uint16_t id = 0; id < 6; ++id) {
    msg::RobotTruth r;
    r.robot_id(id);
    r.pose().x_m(0.1 * id - 0.3);
    r.pose().y_m(-0.05 * id);
    r.pose().heading_rad(3.14159 - id);
    r.vx_mps(0.01 * id);
    r.vy_mps(-0.02 * id);
    r.omega_radps(0.5 * id);
    r.active(id != 2);
    r.answered(id != 4);
    t.robots().push_back(r);
  }
  t.ball_in_goal(msg::GOAL_BLUE);
  t.paused(true);
  t.controls_applied(987);
  t.state_hash(0xDEADBEEFCAFEF00Dull);
  return t;
}

TEST(RefereeJournal, ATickRecordRoundTripsEveryField) {
  const msg::WorldTruth t = sample_truth();
  const std::vector<RefereeOrder> orders = {{"op-1", "penalize", {"blue", "3"}, "pushing"},
                                            {"supervisor/red-2/1", "robot_lost", {"red", "2"}, "exited with code 3"},
                                            {"op-2", "status", {}, ""}};
  auto back = decode_tick(encode_tick(t, orders));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(back->truth == t);  // the generated type's field-by-field equality
  ASSERT_EQ(back->orders.size(), 3u);
  for (size_t i = 0; i < orders.size(); ++i) {
    EXPECT_EQ(back->orders[i].command_id, orders[i].command_id);
    EXPECT_EQ(back->orders[i].verb, orders[i].verb);
    EXPECT_EQ(back->orders[i].args, orders[i].args);
    EXPECT_EQ(back->orders[i].reason, orders[i].reason);
  }
}

TEST(RefereeJournal, EveryCutOfARecordIsRefused) {
  const std::string bytes = encode_tick(sample_truth(), {{"op-1", "pause", {}, ""}});
  for (size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_FALSE(decode_tick(bytes.substr(0, n)).ok()) << "cut at " << n;
  }
  EXPECT_FALSE(decode_tick(bytes + "x").ok());
}

TEST(RefereeJournal, TheHeaderNamesItsMatchAndTellsADifference) {
  const JournalHeader h{"unsw", "cmu", 600.0, 3, "image", false, "half_s: 600\n"};
  auto back = decode_header(encode_header(h));
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(*back == h);
  JournalHeader other = h;
  other.seed = 4;
  EXPECT_FALSE(other == h);
  EXPECT_EQ(h.difference_from(other), "seed 3, not 4");
  other = h;
  other.rules_text = "half_s: 300\n";
  EXPECT_EQ(h.difference_from(other), "other rules");
  EXPECT_FALSE(decode_header("short").ok());
}

}  // namespace
}  // namespace legged::referee
