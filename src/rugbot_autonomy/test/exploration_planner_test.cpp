// SPDX-License-Identifier: BSD-3-Clause
// The planner thread's policy on drawn grids: what is stamped in, the teammates' trails, feedback
// from the cycle while a plan runs, and the search's restart.
#include "rugbot_autonomy/exploration_planner.h"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "test_grids.h"

using namespace rugbot_autonomy;
using rugbot_autonomy::testing::draw;
using rugbot_autonomy::testing::roomWithTwoFrontiers;
using rugbot_autonomy::testing::smallPlanner;

namespace {
ExplorationParams small() {
  ExplorationParams p;
  p.planner = smallPlanner();
  p.victim_radius = 0.2;
  return p;
}
}  // namespace

TEST(ExplorationPlanner, AGoalFailedDuringAPlanIsLeftOutFromTheNextOn) {
  const GridMap g = roomWithTwoFrontiers();
  ExplorationPlanner planner(small());
  ExplorationInput in;
  in.robot = Pose2D{0.85, 0.25, 0.0};
  const Exploration first = planner.plan(g, in);
  ASSERT_TRUE(first.plan.found);
  EXPECT_GT(first.plan.goal.x, 0.8);
  EXPECT_TRUE(first.new_goal);
  planner.goalFailed(first.plan.goal, 0.0);  // queued: the cycle does not wait for the planner
  const Exploration second = planner.plan(g, in);
  ASSERT_TRUE(second.plan.found);
  EXPECT_LT(second.plan.goal.x, 0.3) << "the other side";
  EXPECT_EQ(second.plan.blacklisted, 1);
  EXPECT_FALSE(second.new_goal) << "under a metre from the last logged: not logged again";
  planner.goalFailed(second.plan.goal, 0.0);
  const Exploration none = planner.plan(g, in);
  EXPECT_FALSE(none.plan.found) << "both failed: nothing left";
  EXPECT_FALSE(none.new_goal);
}

TEST(ExplorationPlanner, FeedbackFromTheCycleNeverWaitsForAPlan) {
  // A 20 x 20 m grid, open on every side: each plan takes a while. The cycle's feedback, from
  // another thread meanwhile, is queued and returns at once.
  std::vector<std::string> rows(200, "?" + std::string(198, '.') + "?");
  rows.front() = rows.back() = std::string(200, '?');
  const GridMap g = draw(rows);
  ExplorationPlanner planner(small());
  ExplorationInput in;
  in.robot = Pose2D{10.0, 10.0, 0.0};
  std::atomic<bool> done{false};
  std::atomic<int> sent{0};
  std::thread cycle([&] {
    while (!done && sent < 200) {
      planner.goalFailed(Pose2D{0.15 + 0.001 * sent, 10.0, 0.0}, 0.0);
      planner.goalViewed(Pose2D{19.8, 10.0, 0.0});
      ++sent;
      std::this_thread::yield();
    }
  });
  int plans = 0;
  for (; plans < 3; ++plans) EXPECT_TRUE(planner.plan(g, in).plan.found);
  done = true;
  cycle.join();
  EXPECT_GT(sent.load(), plans) << "the feedback kept coming while the plans ran";
  planner.plan(g, in);
  EXPECT_EQ(planner.looks(), static_cast<std::size_t>(sent.load())) << "every view, none lost";
}

TEST(ExplorationPlanner, FoundVictimsAndDepthObstaclesArePlannedAround) {
  std::vector<std::string> rows(12, "#" + std::string(30, '.') + "?");
  rows.front() = rows.back() = std::string(32, '#');
  const GridMap g = draw(rows);
  ExplorationPlanner planner(small());
  ExplorationInput in;
  in.robot = Pose2D{0.25, 0.55, 0.0};
  const auto nearest = [](const FrontierPlan& p, double x, double y) {
    double d = 1e9;
    for (const Pose2D& q : p.path) d = std::min(d, std::hypot(q.x - x, q.y - y));
    return d;
  };
  EXPECT_LT(nearest(planner.plan(g, in).plan, 1.55, 0.55), 0.1) << "nothing stamped: straight through";
  in.victims = {{1.55, 0.55, 0.1}};
  const Exploration around = planner.plan(g, in);
  ASSERT_TRUE(around.plan.found);
  EXPECT_GE(nearest(around.plan, 1.55, 0.55), 0.2 + 0.15 - 1e-9) << "the victim's disc and the half-width";
  EXPECT_FALSE(around.explored) << "no teammates, no search: the grid is what is explored";
  // A wall of depth obstacles across the corridor (below the lasers): the frontier beyond is cut off.
  in.victims.clear();
  for (int j = 1; j <= 10; ++j) in.below.push_back({2.05, 0.05 + 0.1 * j, 0.1});
  EXPECT_FALSE(planner.plan(g, in).plan.found);
}

TEST(ExplorationPlanner, TeammatesLeaveATrailOfPlacesHalfAMetreApart) {
  const GridMap g = roomWithTwoFrontiers();
  ExplorationParams p = small();
  p.planner.teammate_radius = 0.5;
  p.planner.teammate_cost = 2.0;
  ExplorationPlanner planner(p);
  ExplorationInput in;
  in.robot = Pose2D{0.85, 0.25, 0.0};
  for (double x : {1.05, 1.1, 1.3, 1.6}) {
    in.teammates = {Pose2D{x, 0.25, 0.0}};
    planner.plan(g, in);
  }
  ASSERT_EQ(planner.teammateTrail().size(), 2u) << "1.05 and 1.6: the others within 0.5 m of one kept";
  in.teammates.clear();  // gone from sight: where it was still counts
  const Exploration e = planner.plan(g, in);
  ASSERT_TRUE(e.plan.found);
  EXPECT_LT(e.plan.goal.x, 0.3) << "the side the teammate was at is left to it";
}

TEST(ExplorationPlanner, ATeammatesMapEndsTheFrontiersItHasMapped) {
  const GridMap g = roomWithTwoFrontiers();
  ExplorationPlanner planner(small());
  ExplorationInput in;
  in.robot = Pose2D{0.85, 0.25, 0.0};
  // The teammate has mapped the right end: its frontier is explored.
  GridMap right = g;
  for (int j = 1; j <= 4; ++j) right.cells[static_cast<std::size_t>(right.index(11, j))] = 0;
  in.teammate_maps = {PlacedGrid{right, Pose2D{}}};
  const Exploration e = planner.plan(g, in);
  ASSERT_TRUE(e.explored);
  EXPECT_EQ(e.explored->at(11, 2), 0);
  ASSERT_TRUE(e.plan.found);
  EXPECT_LT(e.plan.goal.x, 0.3) << "only the left frontier is left";
}

TEST(ExplorationPlanner, TheSearchStartsOverOnceAllTheMapWasLookedAt) {
  const GridMap closed = draw({
      "############",
      "#..........#",
      "#..........#",
      "#..........#",
      "#..........#",
      "############",
  });
  ExplorationParams p = small();
  p.search = true;
  p.coverage.range = 2.0;
  p.coverage.fov = 1.0;
  p.coverage.footprint_radius = 0.15;
  p.coverage.victim_radius = 0.05;  // a cell counts only where a camera looked
  ExplorationPlanner planner(p);
  ExplorationInput in;
  in.robot = Pose2D{0.15, 0.25, 0.0};  // facing the room from its west end
  const Exploration first = planner.plan(closed, in);
  ASSERT_TRUE(first.explored);
  EXPECT_FALSE(first.search_restarted);
  EXPECT_GT(first.looked_cells, 0u);
  EXPECT_TRUE(first.plan.found) << "the cells beside the robot are not looked at yet";
  // Looked along every row from the west end: nothing left to search, so it starts over.
  in.views = {Pose2D{0.15, 0.15, 0.0}, Pose2D{0.15, 0.25, 0.0}, Pose2D{0.15, 0.35, 0.0}, Pose2D{0.15, 0.45, 0.0}};
  const Exploration all = planner.plan(closed, in);
  EXPECT_FALSE(all.plan.found);
  EXPECT_EQ(all.plan.frontiers, 0);
  EXPECT_TRUE(all.search_restarted);
  EXPECT_EQ(all.free_cells, 40u);
  in.views.clear();
  const Exploration again = planner.plan(closed, in);
  EXPECT_LT(again.looked_cells, all.looked_cells) << "the coverage was cleared";
}

TEST(ExplorationPlanner, RejectsBadParameters) {
  ExplorationParams p = small();
  p.victim_radius = -0.1;
  EXPECT_THROW(ExplorationPlanner{p}, std::invalid_argument);
  p = small();
  p.planner.inscribed_radius = -1.0;
  EXPECT_THROW(ExplorationPlanner{p}, std::invalid_argument);
}
