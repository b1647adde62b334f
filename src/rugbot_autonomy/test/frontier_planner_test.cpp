// SPDX-License-Identifier: BSD-3-Clause
// The frontier planner on small hand-drawn grids.
#include "rugbot_autonomy/frontier_planner.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace rugbot_autonomy;

namespace {
/** '#' occupied, '.' free, '?' unknown; row 0 of `rows` is the top (largest y). 0.1 m cells. */
GridMap draw(const std::vector<std::string>& rows) {
  GridMap g;
  g.resolution = 0.1;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  g.cells.resize(static_cast<std::size_t>(g.width * g.height));
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const char c = rows[static_cast<std::size_t>(g.height - 1 - j)][static_cast<std::size_t>(i)];
      g.cells[static_cast<std::size_t>(g.index(i, j))] = c == '#' ? 100 : c == '.' ? 0 : -1;
    }
  return g;
}

FrontierPlannerParams small() {
  FrontierPlannerParams p;
  p.inscribed_radius = 0.15;  // 1.5 cells: a gap of 4 free cells passes, 2 do not
  p.inflation_radius = 0.25;
  p.min_frontier_cells = 2;
  p.min_goal_distance = 0.2;
  p.escape_radius = 0.0;
  return p;
}
}  // namespace

// Two openings to unknown space: a near one behind a wall gap too narrow for the robot, a far one
// through a wide corridor. The near one is unreachable and never chosen.
const std::vector<std::string> kTwoFrontiers = {
    "##############????",
    "#............#????",
    "#............#????",
    "#.............????",
    "#.............????",
    "#.............????",
    "#.............????",
    "#............#????",
    "#............#????",
    "#######..#####????",
    "??????????????????",
};

TEST(FrontierPlanner, ChoosesTheReachableFrontierNotTheNearestUnreachableOne) {
  const GridMap g = draw(kTwoFrontiers);
  FrontierPlanner planner(small());
  // Robot at cell (7, 3): right above the narrow gap (cells 7-8 of row 9 from the top).
  const FrontierPlan p = planner.plan(g, 0.75, 0.45);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.goal.x, 1.35, 1e-9) << "the corridor's mouth at x = 13";
  EXPECT_EQ(p.frontiers, 1) << "the gap's frontier is unreachable, so not even counted";
  ASSERT_GE(p.path.size(), 2u);
  EXPECT_NEAR(p.path.front().x, 0.75, 1e-9);
  EXPECT_NEAR(p.path.front().y, 0.45, 1e-9);
  EXPECT_EQ(p.path.back().x, p.goal.x);
  // The path keeps off the walls: no cell of it is within the inscribed radius of one.
  for (const Pose2D& q : p.path) {
    int i, j;
    g.cellOf(q.x, q.y, &i, &j);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) EXPECT_NE(g.at(i + di, j + dj), 100) << q.x << " " << q.y;
  }
}

namespace {
/** @brief A room with frontiers left and right. */
GridMap roomWithTwoFrontiers() {
  return draw({
      "############",
      "?..........?",
      "?..........?",
      "?..........?",
      "?..........?",
      "############",
  });
}
}  // namespace

TEST(FrontierPlanner, AFailedGoalIsNotChosenTwice) {
  // Frontiers left and right of a room; the robot nearer the right one.
  const GridMap g = roomWithTwoFrontiers();
  FrontierPlanner planner(small());
  FrontierPlan p = planner.plan(g, 0.85, 0.25);
  ASSERT_TRUE(p.found);
  EXPECT_GT(p.goal.x, 0.8);
  planner.blacklist(p.goal);
  p = planner.plan(g, 0.85, 0.25);
  ASSERT_TRUE(p.found);
  EXPECT_LT(p.goal.x, 0.3) << "the other side";
  EXPECT_EQ(p.blacklisted, 1);
  planner.blacklist(p.goal);
  p = planner.plan(g, 0.85, 0.25);
  EXPECT_FALSE(p.found) << "both failed: nothing left";
  EXPECT_EQ(p.frontiers, 2);
}

TEST(FrontierPlanner, AFailedGoalIsLeftOutForBlacklistTimeThenTriedAgain) {
  const GridMap g = roomWithTwoFrontiers();
  FrontierPlannerParams params = small();
  params.blacklist_time = 60.0;
  FrontierPlanner planner(params);
  const FrontierPlan first = planner.plan(g, 0.85, 0.25, 100.0);
  ASSERT_TRUE(first.found);
  planner.blacklist(first.goal, 100.0);
  EXPECT_EQ(planner.blacklisted(159.0), 1u);
  EXPECT_GT(std::abs(planner.plan(g, 0.85, 0.25, 159.0).goal.x - first.goal.x), 0.3) << "the other side meanwhile";
  EXPECT_EQ(planner.blacklisted(160.0), 0u);
  const FrontierPlan again = planner.plan(g, 0.85, 0.25, 160.0);
  ASSERT_TRUE(again.found);
  EXPECT_NEAR(again.goal.x, first.goal.x, 1e-9);
  EXPECT_EQ(again.blacklisted, 0);
  params.blacklist_time = -1.0;
  EXPECT_THROW(FrontierPlanner{params}, std::invalid_argument);
}

TEST(FrontierPlanner, AFrontierNearATeammateIsLeftToIt) {
  // The robot nearer the right frontier; a teammate is (or was) beside it: the far side is cheaper now.
  const GridMap g = roomWithTwoFrontiers();
  FrontierPlannerParams params = small();
  params.teammate_radius = 0.5;
  params.teammate_cost = 2.0;
  FrontierPlanner planner(params);
  EXPECT_GT(planner.plan(g, 0.85, 0.25).goal.x, 0.8);
  const FrontierPlan p = planner.plan(g, 0.85, 0.25, 0.0, {Pose2D{1.05, 0.25, 0.0}});
  ASSERT_TRUE(p.found);
  EXPECT_LT(p.goal.x, 0.3) << "the teammate's side was chosen";
  // A teammate far from both frontiers changes nothing; the nearest place counts, not their number.
  EXPECT_GT(planner.plan(g, 0.85, 0.25, 0.0, {Pose2D{0.6, 0.25, 0.0}}).goal.x, 0.8);
  EXPECT_LT(planner.plan(g, 0.85, 0.25, 0.0, {Pose2D{1.05, 0.25, 0.0}, Pose2D{1.05, 0.3, 0.0}}).goal.x, 0.3);
  params.teammate_radius = 0.0;
  EXPECT_THROW(FrontierPlanner{params}, std::invalid_argument);
}

TEST(FrontierPlanner, TheRobotSearchesItsOwnAreaFirstThenTheRest) {
  // The robot nearer the right frontier; its operator gave it the left part. The area's frame is
  // turned 180 deg about (1.2, 0.6) in the grid: its box [0.6, 1.2] x [0, 0.6] is grid x 0 .. 0.6.
  const GridMap g = roomWithTwoFrontiers();
  FrontierPlanner planner(small());
  SearchArea left{0.6, 0.0, 1.2, 0.6, Pose2D{1.2, 0.6, M_PI}};
  EXPECT_TRUE(left.contains(0.1, 0.3));
  EXPECT_FALSE(left.contains(1.1, 0.3));
  EXPECT_FALSE(left.contains(0.1, -0.1));
  const FrontierPlan p = planner.plan(g, 0.85, 0.25, 0.0, {}, nullptr, &left);
  ASSERT_TRUE(p.found);
  EXPECT_LT(p.goal.x, 0.3) << "the far frontier in its own area";
  // Its area searched (no frontier in it), it goes on into the rest: the nearer frontier again.
  SearchArea elsewhere{5.0, 5.0, 6.0, 6.0, Pose2D{}};
  const FrontierPlan q = planner.plan(g, 0.85, 0.25, 0.0, {}, nullptr, &elsewhere);
  ASSERT_TRUE(q.found);
  EXPECT_GT(q.goal.x, 0.8);
  EXPECT_GT(q.cost, small().outside_area_cost);
  FrontierPlannerParams bad = small();
  bad.outside_area_cost = -1.0;
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
}

TEST(FrontierPlanner, NothingToExploreOrNoGridGivesNoPlan) {
  FrontierPlanner planner(small());
  const GridMap closed = draw({"#####", "#...#", "#...#", "#...#", "#####"});
  EXPECT_FALSE(planner.plan(closed, 0.25, 0.25).found);
  EXPECT_FALSE(planner.plan(GridMap{}, 0.0, 0.0).found);
  EXPECT_FALSE(planner.plan(closed, 5.0, 5.0).found) << "robot off the grid";
  FrontierPlannerParams bad;
  bad.inflation_radius = 0.1;  // below the inscribed radius
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
}
