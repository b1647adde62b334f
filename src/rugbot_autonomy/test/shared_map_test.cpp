// SPDX-License-Identifier: BSD-3-Clause
// A teammate's map fills the unknown cells of the robot's own, through the maps' relative pose;
// the frontier planner then leaves what the teammate mapped alone.
#include "rugbot_autonomy/shared_map.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "rugbot_autonomy/frontier_planner.h"

using namespace rugbot_autonomy;

namespace {
/** width x height cells of 0.1 m, all `value`, origin (ox, oy). */
GridMap filled(int width, int height, int8_t value, double ox = 0.0, double oy = 0.0) {
  GridMap g;
  g.resolution = 0.1;
  g.width = width;
  g.height = height;
  g.origin_x = ox;
  g.origin_y = oy;
  g.cells.assign(static_cast<std::size_t>(width * height), value);
  return g;
}
}  // namespace

TEST(SharedMap, UnknownCellsAreTakenFromTheTeammatesMapThroughTheirRelativePose) {
  GridMap own = filled(10, 10, -1);
  own.cells[static_cast<std::size_t>(own.index(0, 0))] = 0;  // known here: stays, whatever the other says
  // The teammate's map: 3 x 2 cells, cell (2, 0) occupied; its frame is 1 m along x and turned
  // 90 deg in ours, so its x axis is our y axis.
  GridMap other = filled(3, 2, 0);
  other.cells[static_cast<std::size_t>(other.index(2, 0))] = 100;
  fillUnknownFrom(other, Pose2D{1.0, 0.0, M_PI / 2}, &own);
  // Its cell (i, j) centre (0.1 i + 0.05, 0.1 j + 0.05) is ours (1 - 0.1 j - 0.05, 0.1 i + 0.05).
  EXPECT_EQ(own.at(9, 2), 100) << "its occupied cell (2, 0) lands on our (9, 2)";
  EXPECT_EQ(own.at(9, 0), 0);
  EXPECT_EQ(own.at(8, 1), 0);
  EXPECT_EQ(own.at(7, 0), -1) << "beyond its map: still unknown";
  EXPECT_EQ(own.at(0, 0), 0);
  int known = 0;
  for (int8_t c : own.cells) known += c >= 0;
  EXPECT_EQ(known, 1 + 6);
  // An unknown cell of the teammate's, or an empty map, fills nothing.
  GridMap none = filled(10, 10, -1);
  fillUnknownFrom(filled(3, 2, -1), Pose2D{}, &none);
  fillUnknownFrom(GridMap{}, Pose2D{}, &none);
  for (int8_t c : none.cells) EXPECT_EQ(c, -1);
}

TEST(SharedMap, AFrontierWhoseUnknownSideATeammateMappedIsNone) {
  // A corridor open at both ends, the robot nearer the right end; a teammate has mapped the right.
  GridMap own = filled(12, 6, 0);
  for (int i = 0; i < 12; ++i) own.cells[static_cast<std::size_t>(own.index(i, 0))] = own.cells[static_cast<std::size_t>(own.index(i, 5))] = 100;
  for (int j = 1; j < 5; ++j) own.cells[static_cast<std::size_t>(own.index(0, j))] = own.cells[static_cast<std::size_t>(own.index(11, j))] = -1;
  FrontierPlannerParams params;
  params.inscribed_radius = 0.15;
  params.inflation_radius = 0.25;
  params.min_frontier_cells = 2;
  params.min_goal_distance = 0.2;
  params.escape_radius = 0.0;
  FrontierPlanner planner(params);
  ASSERT_GT(planner.plan(own, 0.85, 0.25).goal.x, 0.8) << "alone, the near (right) end";
  GridMap team = own;
  fillUnknownFrom(filled(2, 6, 0, 1.0, 0.0), Pose2D{}, &team);  // the teammate's cells x 1.0..1.2
  const FrontierPlan p = planner.plan(own, 0.85, 0.25, 0.0, {}, &team);
  ASSERT_TRUE(p.found);
  EXPECT_LT(p.goal.x, 0.3) << "the right end is mapped: the left one is the frontier";
  EXPECT_EQ(p.frontiers, 1);
  fillUnknownFrom(filled(2, 6, 0, -0.1, 0.0), Pose2D{}, &team);  // and the left end
  EXPECT_FALSE(planner.plan(own, 0.85, 0.25, 0.0, {}, &team).found) << "the team has mapped it all";
  GridMap shifted = team;
  shifted.origin_x = 0.05;
  EXPECT_THROW(planner.plan(own, 0.85, 0.25, 0.0, {}, &shifted), std::invalid_argument);
}

TEST(TeamMap, CoversEveryMapAndTakesEachCellFromTheFirstMapThatKnowsIt) {
  // Robot 1's map: 1 m x 0.5 m of free cells at the team origin. Robot 2's: 0.5 m x 0.3 m, its
  // frame 2 m along x and turned 90 deg; its first column is occupied.
  GridMap one = filled(10, 5, 0);
  one.cells[static_cast<std::size_t>(one.index(9, 4))] = -1;  // unknown to robot 1
  GridMap two = filled(5, 3, 0);
  for (int j = 0; j < 3; ++j) two.cells[static_cast<std::size_t>(two.index(0, j))] = 100;
  const GridMap team = teamMap({{&one, Pose2D{}}, {&two, Pose2D{2.0, 0.0, M_PI / 2}}}, 0.1);
  // Robot 2's footprint is x in [1.7, 2.0], y in [0, 0.5] in the team frame: the union is
  // x in [0, 2], y in [0, 0.5].
  EXPECT_NEAR(team.origin_x, 0.0, 1e-9);
  EXPECT_NEAR(team.origin_y, 0.0, 1e-9);
  EXPECT_EQ(team.width, 20);
  EXPECT_EQ(team.height, 5);
  EXPECT_EQ(team.at(0, 0), 0) << "robot 1's free cell";
  EXPECT_EQ(team.at(9, 4), -1) << "unknown to both";
  EXPECT_EQ(team.at(12, 2), -1) << "between the maps";
  // Robot 2's cell (0, j) centre (0.05, 0.1 j + 0.05) is the team's (2 - 0.1 j - 0.05, 0.05).
  EXPECT_EQ(team.at(19, 0), 100);
  EXPECT_EQ(team.at(17, 0), 100);
  EXPECT_EQ(team.at(18, 1), 0);
}

TEST(TeamMap, AKnownCellOfAnEarlierMapWinsAndEmptyMapsAreSkipped) {
  GridMap one = filled(4, 4, 0);
  GridMap two = filled(4, 4, 100, 0.2, 0.0);  // overlaps robot 1's map on its right half
  GridMap empty;
  const GridMap team = teamMap({{&empty, Pose2D{}}, {&one, Pose2D{}}, {&two, Pose2D{}}}, 0.1);
  EXPECT_EQ(team.width, 6);
  EXPECT_EQ(team.height, 4);
  EXPECT_EQ(team.at(3, 0), 0) << "both know it: robot 1's";
  EXPECT_EQ(team.at(5, 0), 100) << "only robot 2 knows it";
  EXPECT_TRUE(teamMap({}, 0.1).cells.empty());
  EXPECT_TRUE(teamMap({{&empty, Pose2D{}}}, 0.1).cells.empty());
  EXPECT_THROW(teamMap({{&one, Pose2D{}}}, 0.0), std::invalid_argument);
}
