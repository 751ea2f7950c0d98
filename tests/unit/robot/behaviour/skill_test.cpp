#include "robot/behaviour/skill.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "robot/behaviour/behaviour_output.h"

namespace legged::robot {
namespace {

TEST(Skill, EveryNameRoundTrips) {
  for (Skill s : kSkills) {
    const auto back = skill_from_name(skill_name(s));
    ASSERT_TRUE(back.has_value()) << skill_name(s);
    EXPECT_EQ(*back, s) << skill_name(s);
  }
}

TEST(Skill, EveryEnumeratorHasItsOwnName) {
  std::set<std::string> names;
  for (Skill s : kSkills) {
    const std::string name = skill_name(s);
    EXPECT_NE(name, "?");
    EXPECT_FALSE(name.empty());
    EXPECT_TRUE(names.insert(name).second) << "two skills named " << name;
  }
  EXPECT_EQ(names.size(), kSkills.size());
  for (size_t i = 0; i < kSkills.size(); ++i) EXPECT_EQ(static_cast<size_t>(kSkills[i]), i);
}

TEST(Skill, AnUnknownNameIsRejected) {
  for (const char* name : {"", "Stand", "stand ", "forward", "forward.kick.approach", "challenge.gobehind",
                           "forward.getbehind+fenced", "?"}) {
    EXPECT_FALSE(skill_from_name(name).has_value()) << '"' << name << '"';
  }
}

TEST(Skill, OnlyPushAndApproachGoForTheBall) {
  for (Skill s : kSkills) EXPECT_EQ(goes_for_ball(s), s == Skill::kPush || s == Skill::kApproach) << skill_name(s);
}

TEST(Skill, TheLabelIsTheNameThenTheStepThePlannerAndTheFence) {
  BehaviourOutput out;
  EXPECT_EQ(out.skill_label(), "stand");
  out.skill = Skill::kForwardKick;
  out.skill_step = "approach";
  EXPECT_EQ(out.skill_label(), "forward.kick.approach");
  out.fenced = true;
  EXPECT_EQ(out.skill_label(), "forward.kick.approach+fenced");
  out = BehaviourOutput{};
  out.skill = Skill::kChallenge;
  out.skill_step = "gobehind";
  out.planned = true;
  EXPECT_EQ(out.skill_label(), "challenge.gobehind.planned");
  out = BehaviourOutput{};
  out.skill = Skill::kForwardGetBehind;
  out.fenced = true;
  EXPECT_EQ(out.skill_label(), "forward.getbehind+fenced");
}

static_assert(skill_from_name("push") == Skill::kPush);
static_assert(!skill_from_name("pushes").has_value());

}  // namespace
}  // namespace legged::robot
