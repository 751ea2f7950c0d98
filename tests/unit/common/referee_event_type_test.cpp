#include "common/core/referee_event_type.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace legged {
namespace {

TEST(RefereeEventType, EveryNameRoundTrips) {
  for (RefereeEventType t : kRefereeEventTypes) {
    const auto back = referee_event_type_from_name(referee_event_type_name(t));
    ASSERT_TRUE(back.has_value()) << referee_event_type_name(t);
    EXPECT_EQ(*back, t) << referee_event_type_name(t);
  }
}

TEST(RefereeEventType, EveryEnumeratorHasItsOwnNameWithinTheWireBound) {
  std::set<std::string> names;
  for (RefereeEventType t : kRefereeEventTypes) {
    const std::string name = referee_event_type_name(t);
    EXPECT_NE(name, "?");
    EXPECT_FALSE(name.empty());
    EXPECT_LE(name.size(), 32u) << name;  // idl/referee.idl: string<32> type
    EXPECT_TRUE(names.insert(name).second) << "two enumerators named " << name;
  }
  EXPECT_EQ(names.size(), kRefereeEventTypes.size());
  // kRefereeEventTypes lists every enumerator once, in declaration order.
  for (size_t i = 0; i < kRefereeEventTypes.size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(kRefereeEventTypes[i]), i);
  }
}

TEST(RefereeEventType, TheWireNamesAreThoseOfTheResultFilesAndLogs) {
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kKickoff), "kickoff");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kGoal), "goal");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kHalfTime), "half_time");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kSecondHalf), "second_half");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kFinished), "finished");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kPenalized), "penalized");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kDropball), "dropball");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kRobotsSeparated), "robots_separated");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kApplied), "applied");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kRejected), "rejected");
  EXPECT_STREQ(referee_event_type_name(RefereeEventType::kHeld), "held");
  EXPECT_EQ(answer_event_type(true), RefereeEventType::kApplied);
  EXPECT_EQ(answer_event_type(false), RefereeEventType::kRejected);
}

TEST(RefereeEventType, AnUnknownNameIsRejected) {
  for (const char* name : {"", "Goal", "GOAL", "goal ", " goal", "kick_off", "half-time", "penalised", "?", "gate"}) {
    EXPECT_FALSE(referee_event_type_from_name(name).has_value()) << '"' << name << '"';
  }
}

static_assert(referee_event_type_from_name("goal") == RefereeEventType::kGoal);
static_assert(!referee_event_type_from_name("goals").has_value());

}  // namespace
}  // namespace legged
