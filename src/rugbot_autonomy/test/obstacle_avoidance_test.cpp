// SPDX-License-Identifier: BSD-3-Clause
// Eq. (2) and (3) on given severities.
#include "rugbot_autonomy/obstacle_avoidance.h"

#include <gtest/gtest.h>

using namespace rugbot_autonomy;
using rugbot_perception::Direction;
using rugbot_perception::Flag;

TEST(ObstacleAvoidance, EquationsTwoAndThree) {
  ObstacleAvoidance oa;
  oa.initialize("obstacle_avoidance", MapParameterSource{});
  rugbot_perception::Situation s;
  auto& o = s[Flag::kObstacle];
  o[Direction::kFront] = 0.4;
  o[Direction::kLeft] = 0.2;
  o[Direction::kRight] = 0.6;
  BehaviourInput in;
  in.situation = &s;
  TrackCommand cmd;
  EXPECT_EQ(oa.start(in, &cmd), Status::kFinished);
  EXPECT_DOUBLE_EQ(cmd.left, 1.75 * 0.6 - 1.25 * 0.6);   // right obstacle slows the left track
  EXPECT_DOUBLE_EQ(cmd.right, 1.75 * 0.6 - 1.25 * 0.2);
  EXPECT_FALSE(oa.sequenceUnfinished());
  EXPECT_TRUE(oa.handles(Flag::kObstacle));
  EXPECT_FALSE(oa.handles(Flag::kStuck));
}

TEST(ObstacleAvoidance, SlowerArenaProfile) {
  ObstacleAvoidance oa;
  oa.initialize("oa", MapParameterSource({{"v_fwd", 0.5}, {"v_rot", 0.3}}));
  rugbot_perception::Situation s;
  s[Flag::kObstacle][Direction::kFront] = 0.1;  // open space
  BehaviourInput in;
  in.situation = &s;
  TrackCommand cmd;
  oa.start(in, &cmd);
  EXPECT_DOUBLE_EQ(cmd.left, 0.45);
  EXPECT_DOUBLE_EQ(cmd.right, 0.45);
}
