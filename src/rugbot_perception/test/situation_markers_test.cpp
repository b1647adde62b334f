// SPDX-License-Identifier: BSD-3-Clause
// The severity markers: one fan a front-laser sector, one strip an inclined sector, a text of the
// set flags; colours from green (0) to red (1); ids stable from call to call.
#include <gtest/gtest.h>

#include "rugbot_perception/situation_markers.h"

namespace rugbot_perception {
namespace {

SituationLayout layout() {
  SituationLayout l;
  l.obstacle_right = Fan{0.2, 0.0, -2.0944, -0.5236, 0.7};
  l.obstacle_front = Fan{0.2, 0.0, -0.5236, 0.5236, 0.7};
  l.obstacle_left = Fan{0.2, 0.0, 0.5236, 2.0944, 0.7};
  l.ditch_right = Strip{0.33, -0.49, -0.11};
  l.ditch_front = Strip{0.33, -0.11, 0.11};
  l.ditch_left = Strip{0.33, 0.11, 0.49};
  return l;
}

TEST(SituationMarkers, SectorsColouredBySeverityAndTheSetFlagsNamed) {
  Situation s;
  s[Flag::kObstacle].set = true;
  s[Flag::kObstacle][Direction::kFront] = 1.0;
  s[Flag::kObstacle].severity = 1.0;
  s[Flag::kDitch][Direction::kLeft] = 0.5;
  std_msgs::Header header;
  header.frame_id = "base_link";
  const visualization_msgs::MarkerArray m = situationMarkers(s, layout(), header);
  ASSERT_EQ(m.markers.size(), 7u);
  const auto& right = m.markers[0];
  const auto& front = m.markers[1];
  EXPECT_EQ(front.ns, "obstacle");
  EXPECT_EQ(front.type, visualization_msgs::Marker::TRIANGLE_LIST);
  EXPECT_EQ(front.header.frame_id, "base_link");
  EXPECT_EQ(front.points.size() % 3, 0u);
  EXPECT_FLOAT_EQ(front.color.r, 1.0f);  // severity 1: red
  EXPECT_FLOAT_EQ(front.color.g, 0.0f);
  EXPECT_FLOAT_EQ(right.color.r, 0.0f);  // severity 0: green
  EXPECT_FLOAT_EQ(right.color.g, 1.0f);
  EXPECT_LT(right.color.a, front.color.a);
  // Every fan point lies within the radius of the fan's centre.
  for (const auto& p : front.points) EXPECT_LE(std::hypot(p.x - 0.2, p.y), 0.7 + 1e-9);
  const auto& ditch_left = m.markers[5];
  EXPECT_EQ(ditch_left.ns, "ditch");
  EXPECT_NEAR(ditch_left.pose.position.y, 0.30, 1e-9);
  EXPECT_NEAR(ditch_left.scale.y, 0.38, 1e-9);
  EXPECT_FLOAT_EQ(ditch_left.color.r, 1.0f);  // 0.5: yellow
  EXPECT_FLOAT_EQ(ditch_left.color.g, 1.0f);
  const auto& text = m.markers[6];
  EXPECT_EQ(text.type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(text.text, "obstacle 1.00");
  EXPECT_EQ(situationMarkers(Situation(), layout(), header).markers[6].text, "clear");
}

}  // namespace
}  // namespace rugbot_perception
