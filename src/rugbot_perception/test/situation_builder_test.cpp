// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/situation_builder.h"

#include <stdexcept>

#include <gtest/gtest.h>

using namespace rugbot_perception;

TEST(SituationBuilder, EveryFlagCarriesItsStaticPriority) {
  SituationParams p;
  p.priorities[static_cast<std::size_t>(Flag::kStuck)] = 0.75;
  const Situation s = SituationBuilder(p).empty();
  EXPECT_DOUBLE_EQ(s[Flag::kStuck].priority, 0.75);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle].priority, 0.5);
  for (const FlagState& f : s.flags) EXPECT_FALSE(f.set);
}

TEST(SituationBuilder, FrontLaserFillsTheObstacleFlag) {
  Situation s = SituationBuilder(SituationParams{}).empty();
  FrontSeverities front;
  front.front = 0.4;
  front.left = 0.7;
  front.right = 0.1;
  front.obstacle = true;
  SituationBuilder::applyFrontLaser(front, &s);
  EXPECT_TRUE(s[Flag::kObstacle].set);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle][Direction::kLeft], 0.7);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle][Direction::kBack], 0.0);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle].severity, 0.7);
}

TEST(SituationBuilder, RejectsPrioritiesOutsideUnitRange) {
  SituationParams p;
  p.priorities[0] = 1.5;
  EXPECT_THROW(SituationBuilder{p}, std::invalid_argument);
}

TEST(Situation, FlagNamesMatchTheConfigKeys) {
  EXPECT_STREQ(flagName(Flag::kObstacle), "obstacle");
  EXPECT_STREQ(flagName(Flag::kPlannerTimer), "planner_timer");
  EXPECT_STREQ(flagName(Flag::kDetectedVictimWaitingForUser), "detected_victim_waiting_for_user");
}

TEST(SituationBuilder, StuckAttitudeAndStallFlags) {
  Situation s = SituationBuilder(SituationParams{}).empty();
  SituationBuilder::applyStuck(true, &s);
  EXPECT_TRUE(s[Flag::kStuck].set);
  EXPECT_DOUBLE_EQ(s[Flag::kStuck].severity, 1.0);
  AttitudeSeverity a;
  a.set = true;
  a.severity = a.right = 0.5;
  SituationBuilder::applyAttitude(a, &s);
  EXPECT_TRUE(s[Flag::kRollPitch].set);
  EXPECT_DOUBLE_EQ(s[Flag::kRollPitch][Direction::kRight], 0.5);
  SituationBuilder::applyStall(false, true, false, &s);
  EXPECT_TRUE(s[Flag::kMotorsStalling].set);
  EXPECT_DOUBLE_EQ(s[Flag::kMotorsStalling][Direction::kRight], 1.0);
  EXPECT_DOUBLE_EQ(s[Flag::kMotorsStalling][Direction::kLeft], 0.0);
  SituationBuilder::applyStall(false, false, false, &s);
  EXPECT_FALSE(s[Flag::kMotorsStalling].set);
}

namespace rugbot_perception {
TEST(VictimFlags, PendingVictimsRaiseTheirDetectorsFlagsAndWaitForTheOperator) {
  VictimFlagParams p;
  VictimSummary warm;
  warm.thermal_evidence = 0.8;
  warm.first_seen = 10.0;
  warm.last_seen = 12.0;
  VictimSummary moving = warm;
  moving.thermal_evidence = 0.0;
  moving.motion_evidence = 0.7;
  VictimFlags f = victimFlags({warm}, 13.0, p);
  EXPECT_TRUE(f.ir);
  EXPECT_FALSE(f.motion);
  EXPECT_TRUE(f.waiting);
  f = victimFlags({warm, moving}, 14.5, p);  // 2.5 s after the last sighting: no longer "just now"
  EXPECT_FALSE(f.ir || f.motion);
  EXPECT_TRUE(f.waiting);
  EXPECT_FALSE(victimFlags({warm}, 70.1, p).waiting) << "the wait for the operator times out";
  warm.last_seen = 70.0;  // still in view after the wait: it no longer holds the robot either
  EXPECT_FALSE(victimFlags({warm}, 70.1, p).ir);
  warm.last_seen = 12.0;
  warm.pending = false;  // confirmed or discarded
  f = victimFlags({warm}, 12.5, p);
  EXPECT_FALSE(f.ir || f.motion || f.waiting);

  SituationBuilder b{SituationParams()};
  Situation s = b.empty();
  SituationBuilder::applyVictims(VictimFlags{true, false, true}, &s);
  EXPECT_TRUE(s[Flag::kIrDetectedVictim].set);
  EXPECT_DOUBLE_EQ(s[Flag::kIrDetectedVictim].severity, 1.0);
  EXPECT_FALSE(s[Flag::kMotionDetectorDetectedVictim].set);
  EXPECT_TRUE(s[Flag::kDetectedVictimWaitingForUser].set);
  EXPECT_DOUBLE_EQ(s[Flag::kDetectedVictimWaitingForUser].priority, 1.0);
}
}  // namespace rugbot_perception
