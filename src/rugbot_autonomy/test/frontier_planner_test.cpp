// SPDX-License-Identifier: BSD-3-Clause
// The frontier planner on small hand-drawn grids.
#include "rugbot_autonomy/frontier_planner.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rugbot_common/grid_line.h"
#include "test_grids.h"

using namespace rugbot_autonomy;

using rugbot_autonomy::testing::draw;
using rugbot_autonomy::testing::roomWithTwoFrontiers;
using rugbot_autonomy::testing::smallPlanner;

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
  FrontierPlanner planner(smallPlanner());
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


TEST(FrontierPlanner, AFailedGoalIsNotChosenTwice) {
  // Frontiers left and right of a room; the robot nearer the right one.
  const GridMap g = roomWithTwoFrontiers();
  FrontierPlanner planner(smallPlanner());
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
  FrontierPlannerParams params = smallPlanner();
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
  FrontierPlannerParams params = smallPlanner();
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
  FrontierPlanner planner(smallPlanner());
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
  EXPECT_GT(q.cost, smallPlanner().outside_area_cost);
  FrontierPlannerParams bad = smallPlanner();
  bad.outside_area_cost = -1.0;
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
}

TEST(FrontierPlanner, NothingToExploreOrNoGridGivesNoPlan) {
  FrontierPlanner planner(smallPlanner());
  const GridMap closed = draw({"#####", "#...#", "#...#", "#...#", "#####"});
  EXPECT_FALSE(planner.plan(closed, 0.25, 0.25).found);
  EXPECT_FALSE(planner.plan(GridMap{}, 0.0, 0.0).found);
  EXPECT_FALSE(planner.plan(closed, 5.0, 5.0).found) << "robot off the grid";
  FrontierPlannerParams bad;
  bad.inflation_radius = 0.1;  // below the inscribed radius
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
}

// An unexplored region the robot stands at the edge of (the cameras have not looked east yet):
// its frontier reaches up to the robot, and its goal is the cheapest cell past the blind spot.
TEST(FrontierPlanner, AFrontierReachingUpToTheRobotIsAGoalFartherIn) {
  std::vector<std::string> rows(12, "#" + std::string(20, '.') + "#");
  rows.front() = rows.back() = std::string(22, '#');
  const GridMap g = draw(rows);
  GridMap known = g;
  for (int j = 1; j <= 10; ++j)
    for (int i = 7; i <= 20; ++i) known.cells[static_cast<std::size_t>(g.index(i, j))] = -1;
  FrontierPlanner planner(smallPlanner());
  const double rx = 0.65, ry = 0.55;  // cell (6, 5), beside the unexplored cells
  const FrontierPlan p = planner.plan(g, rx, ry, 0.0, {}, &known);
  ASSERT_TRUE(p.found);
  EXPECT_GE(std::hypot(p.goal.x - rx, p.goal.y - ry), smallPlanner().min_goal_distance);
  EXPECT_LT(std::hypot(p.goal.x - rx, p.goal.y - ry), 0.35) << "the nearest such cell";
  EXPECT_GE(p.goal.x, rx - 1e-9) << "on the unexplored side";
}

// A found victim lies below the lasers, so the map shows free floor where it is: the nodelet
// stamps it in as a disc, and the path goes round it instead of into the guard's stop.
TEST(FrontierPlanner, AVictimStampedOnTheMapIsPlannedAround) {
  std::vector<std::string> rows(12, "#" + std::string(30, '.') + "?");
  rows.front() = rows.back() = std::string(32, '#');
  GridMap g = draw(rows);
  FrontierPlanner planner(smallPlanner());
  const double rx = 0.25, ry = 0.55, vx = 1.55, vy = 0.55;  // the victim on the straight way east
  const FrontierPlan straight = planner.plan(g, rx, ry);
  ASSERT_TRUE(straight.found);
  double nearest = 1e9;
  for (const Pose2D& q : straight.path) nearest = std::min(nearest, std::hypot(q.x - vx, q.y - vy));
  EXPECT_LT(nearest, 0.1) << "without the victim the path crosses its place";

  fillDisc(&g, vx, vy, 0.2, 100);
  EXPECT_EQ(g.at(15, 5), 100);
  EXPECT_EQ(g.at(15, 7), 100) << "0.2 m off: in the disc";
  EXPECT_EQ(g.at(15, 8), 0) << "0.3 m off: outside";
  const FrontierPlan around = planner.plan(g, rx, ry);
  ASSERT_TRUE(around.found);
  nearest = 1e9;
  for (const Pose2D& q : around.path) nearest = std::min(nearest, std::hypot(q.x - vx, q.y - vy));
  EXPECT_GE(nearest, 0.2 + smallPlanner().inscribed_radius - 1e-9) << "the body's half-width off the disc";
}

// A goal behind the robot needs a turn in place first: slow, and where the tracks' motors stall
// on the simulator's floor. With turn_cost a farther frontier ahead wins over a nearer one behind.
TEST(FrontierPlanner, AFrontierAheadBeatsANearerOneBehind) {
  std::vector<std::string> rows(6, "?" + std::string(20, '.') + "?");
  rows.front() = rows.back() = std::string(22, '#');
  const GridMap g = draw(rows);
  FrontierPlannerParams params = smallPlanner();
  params.turn_cost = 0.4;
  FrontierPlanner planner(params);
  const double x = 1.25, y = 0.25;  // the right frontier (x 2.05) 0.8 m off, the left (x 0.15) 1.1 m
  EXPECT_GT(planner.plan(g, x, y).goal.x, x) << "heading unknown: the nearer";
  EXPECT_GT(planner.plan(g, Pose2D{x, y, 0.0}).goal.x, x) << "facing it";
  const FrontierPlan behind = planner.plan(g, Pose2D{x, y, M_PI});
  ASSERT_TRUE(behind.found);
  EXPECT_LT(behind.goal.x, x) << "facing away from the nearer: the one ahead";
  EXPECT_GT(planner.plan(g, Pose2D{x, y, M_PI / 2}).goal.x, x) << "sideways, the same turn to either: the nearer";
  params.turn_cost = -1.0;
  EXPECT_THROW(FrontierPlanner{params}, std::invalid_argument);
}

// A room with a dead end 0.4 m wide off its west side, where the robot cannot turn round, and
// its east end: each `dead_end` and `east` as drawn ('?' unknown).
namespace {
GridMap deadEndRoom(char dead_end, char east) {
  std::vector<std::string> rows = {
      "########################################",
      "##########.............................#",
      "##########.............................#",
      "##########.............................#",
      "##########.............................#",
      "#......................................#",
      "#......................................#",
      "#......................................#",
      "#......................................#",
      "##########.............................#",
      "##########.............................#",
      "##########.............................#",
      "##########.............................#",
      "########################################",
  };
  for (int r = 5; r <= 8; ++r)
    for (int i = 1; i <= 6; ++i) rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)] = dead_end;
  for (int r = 1; r <= 12; ++r)
    for (int i = 30; i <= 38; ++i) rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(i)] = east;
  return draw(rows);
}
}  // namespace

TEST(FrontierPlanner, ADeadEndNarrowerThanATurnIsLookedIntoFromItsMouth) {
  FrontierPlannerParams params = smallPlanner();
  params.turn_clearance = 0.35;
  FrontierPlanner planner(params);
  const double x = 1.75, y = 0.65;  // the dead end's frontier (x 0.7) 1 m west, the east end's 1.2 m east
  const GridMap both = deadEndRoom('?', '?');
  EXPECT_LT(FrontierPlanner(smallPlanner()).plan(both, 1.25, y).goal.x, 1.0) << "off, at its mouth: into the dead end";
  const FrontierPlan in = planner.plan(both, x, y);
  ASSERT_TRUE(in.found);
  EXPECT_GT(in.goal.x, 1.0) << "the last cell before the mouth where the robot can turn round";
  EXPECT_LT(in.goal.x, x);
  EXPECT_LT(in.path.size(), 7u);
  // Standing there, it has looked in: the east end is next, up to where it can turn round.
  const FrontierPlan next = planner.plan(both, 1.25, y);
  ASSERT_TRUE(next.found);
  EXPECT_GT(next.goal.x, 2.0);
  EXPECT_LT(next.goal.x, 2.95) << "short of the frontier (x 2.95) by the clearance";
  EXPECT_EQ(next.frontiers, 2);
  const FrontierPlan done = planner.plan(deadEndRoom('?', '.'), 1.25, y);
  EXPECT_FALSE(done.found) << "the dead end alone is left, and it was looked into from here";
  EXPECT_EQ(done.frontiers, 1);
  // The same for the search coverage's frontiers: mapped cells not looked at.
  const GridMap mapped = deadEndRoom('.', '.');
  const GridMap unlooked = deadEndRoom('?', '?');
  const FrontierPlan look = planner.plan(mapped, x, y, 0.0, {}, &unlooked);
  ASSERT_TRUE(look.found);
  EXPECT_GT(look.goal.x, 1.0);
  EXPECT_LT(look.goal.x, x);
  params.turn_clearance = -0.1;
  EXPECT_THROW(FrontierPlanner{params}, std::invalid_argument);
}

namespace {
// A pocket in the top left whose mouth (column 7, two cells) is narrower than the robot: the lasers
// mapped its floor up to column 4 through the mouth, not its back (the yellow arena's victim 1).
const std::vector<std::string> kPocket = {
    "####################",
    "#???...#...........#",
    "#???...#...........#",
    "#???...............#",
    "#???...............#",
    "########...........#",
    "#..................#",
    "#..................#",
    "#..................#",
    "#..................#",
    "####################",
};

FrontierPlannerParams viewingPlanner() {
  FrontierPlannerParams p = smallPlanner();
  p.turn_clearance = 0.35;
  p.view_range = 1.5;
  return p;
}

/** @brief Whether the cell centre (x, y) has a sight line over floor to one of the pocket's frontier cells. */
bool seesThePocket(const GridMap& g, double x, double y) {
  int vi, vj;
  g.cellOf(x, y, &vi, &vj);
  for (int tj = 6; tj <= 9; ++tj)
    if (rugbot_common::forEachCellOnLine(vi, vj, 4, tj, [&](int i, int j) { return g.at(i, j) == 0; })) return true;
  return false;
}
}  // namespace

TEST(FrontierPlanner, APocketTooNarrowToEnterIsLookedIntoFromWhereTheRobotCanTurn) {
  const GridMap g = draw(kPocket);
  const double x = 1.75, y = 0.25;  // bottom right
  const FrontierPlan off = FrontierPlanner(smallPlanner()).plan(g, x, y);
  EXPECT_FALSE(off.found) << "without view_range, a frontier no path reaches is left out";
  EXPECT_EQ(off.frontiers, 0);

  FrontierPlanner planner(viewingPlanner());
  const FrontierPlan p = planner.plan(g, x, y);
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.frontiers, 1);
  ASSERT_TRUE(p.face.has_value());
  EXPECT_GT(std::abs(*p.face), M_PI / 2) << "facing west, into the pocket";
  EXPECT_EQ(p.path.back().x, p.goal.x);
  EXPECT_GT(p.goal.x, 0.8) << "outside the mouth";
  EXPECT_LT(std::hypot(p.goal.x - 0.45, p.goal.y - 0.75), 1.5 + 0.3) << "within view_range of the frontier";
  EXPECT_TRUE(seesThePocket(g, p.goal.x, p.goal.y));
  // The goal faces a frontier cell: the heading points at the pocket's mapped edge (column 4).
  const double to_edge = std::atan2(0.75 - p.goal.y, 0.45 - p.goal.x);
  EXPECT_LT(std::abs(normalizeAngle(*p.face - to_edge)), 0.6);
  // Where the robot can turn round: clear of walls by turn_clearance.
  int gi, gj;
  g.cellOf(p.goal.x, p.goal.y, &gi, &gj);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      if (g.at(i, j) == 0) continue;
      EXPECT_GE(std::hypot(i - gi, j - gj) * g.resolution, 0.35 - 1e-9) << i << " " << j;
    }

  // Standing there (the run that got it there may have ended before its turn), the goal is to
  // turn and face it where it stands.
  const FrontierPlan there = planner.plan(g, p.goal.x, p.goal.y);
  ASSERT_TRUE(there.found);
  EXPECT_EQ(there.frontiers, 1);
  EXPECT_EQ(there.path.size(), 1u);
  ASSERT_TRUE(there.face.has_value());
  EXPECT_NEAR(*there.face, *p.face, 1e-9);
  // Mapped by a teammate, the pocket is no frontier.
  GridMap team = g;
  for (int8_t& c : team.cells) c = c < 0 ? 0 : c;
  EXPECT_FALSE(planner.plan(g, x, y, 0.0, {}, &team).found);
  // Out of view_range of every reached cell it is no frontier either, so the search can start over.
  FrontierPlannerParams short_sighted = viewingPlanner();
  short_sighted.view_range = 0.3;
  const FrontierPlan none = FrontierPlanner(short_sighted).plan(g, x, y);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.frontiers, 0);
  FrontierPlannerParams bad = viewingPlanner();
  bad.view_range = -1.0;
  EXPECT_THROW(FrontierPlanner{bad}, std::invalid_argument);
}

TEST(FrontierPlanner, APocketLookedIntoIsNoGoalUntilTheSearchStartsOver) {
  const GridMap g = draw(kPocket);
  const double x = 1.75, y = 0.25;
  FrontierPlanner planner(viewingPlanner());
  const FrontierPlan p = planner.plan(g, x, y);
  ASSERT_TRUE(p.found);
  ASSERT_TRUE(p.face.has_value());
  // Looked in from there and driven off, the robot is not sent back: nothing is left, and the
  // pocket is no frontier (so the search can start over).
  planner.lookedFrom(Pose2D{p.goal.x, p.goal.y, *p.face});
  EXPECT_EQ(planner.looks(), 1u);
  const FrontierPlan after = planner.plan(g, x, y);
  EXPECT_FALSE(after.found);
  EXPECT_EQ(after.frontiers, 0);
  // A look from a place that does not see the pocket (the bottom left, behind its wall) leaves it a goal.
  FrontierPlanner elsewhere(viewingPlanner());
  elsewhere.lookedFrom(Pose2D{0.15, 0.15, 0.0});
  EXPECT_FALSE(seesThePocket(g, 0.15, 0.15));
  EXPECT_TRUE(elsewhere.plan(g, x, y).found);
  // The search starts over: the pocket is a goal again, the same one.
  planner.forgetLooks();
  const FrontierPlan again = planner.plan(g, x, y);
  ASSERT_TRUE(again.found);
  EXPECT_DOUBLE_EQ(again.goal.x, p.goal.x);
  EXPECT_DOUBLE_EQ(again.goal.y, p.goal.y);
}

TEST(FrontierPlanner, AViewGoalCompetesWithTheReachableFrontiersByItsCost) {
  // The pocket, and an opening to unknown space in the east wall: the nearer one wins.
  std::vector<std::string> rows = kPocket;
  for (int r = 6; r <= 9; ++r) rows[static_cast<std::size_t>(r)].back() = '?';
  const GridMap g = draw(rows);
  FrontierPlanner planner(viewingPlanner());
  // Where the robot stands it sees the pocket: a turn to face it costs less than the way east.
  const FrontierPlan here = planner.plan(g, 1.45, 0.35);
  ASSERT_TRUE(here.found);
  EXPECT_EQ(here.frontiers, 2);
  ASSERT_TRUE(here.face.has_value());
  EXPECT_LT(std::hypot(here.goal.x - 1.45, here.goal.y - 0.35), 0.5);
  // Looked into from there, the pocket is done and the opening is the goal.
  planner.lookedFrom(Pose2D{here.goal.x, here.goal.y, *here.face});
  const FrontierPlan east = planner.plan(g, 1.45, 0.35);
  ASSERT_TRUE(east.found);
  EXPECT_EQ(east.frontiers, 1);
  EXPECT_FALSE(east.face.has_value()) << "the opening beside it, not the view into the pocket";
  EXPECT_GT(east.goal.x, 1.5);
  planner.forgetLooks();
  const FrontierPlan west = planner.plan(g, 0.35, 0.25);
  ASSERT_TRUE(west.found);
  EXPECT_TRUE(west.face.has_value()) << "below the pocket, the view into it";

  // A gap in a wall beside reachable floor is no pocket: the unknown lies right behind the wall,
  // within a body's width of the floor (a wall the map has a hole in), and it is left out.
  const FrontierPlan gap = planner.plan(draw(kTwoFrontiers), 0.75, 0.45);
  ASSERT_TRUE(gap.found);
  EXPECT_NEAR(gap.goal.x, 1.35, 0.4) << "towards the corridor's mouth at x = 13";
  EXPECT_FALSE(gap.face.has_value());
  EXPECT_EQ(gap.frontiers, 1);
}

TEST(GridMap, ForEachOccupiedWithinVisitsTheWallCellsInTheDiscOnly) {
  // 0.1 m cells; a wall along the top row, an unknown cell and one half-occupied (40 %) cell.
  GridMap g = draw({"##########",  //
                     "....?.....",  //
                     "..........",  //
                     ".........."});
  g.cells[static_cast<std::size_t>(g.index(0, 0))] = 40;
  std::vector<std::pair<double, double>> seen;
  // Centred on cell (2, 1): the wall row (y 0.35) lies 0.2 m up; within 0.25 m only cells 1..3 of it.
  forEachOccupiedWithin(g, 0.25, 0.15, 0.25, 50, [&](double x, double y) { seen.emplace_back(x, y); });
  ASSERT_EQ(seen.size(), 3u);
  for (const auto& [x, y] : seen) {
    EXPECT_NEAR(y, 0.35, 1e-9);
    EXPECT_LE(std::hypot(x - 0.25, y - 0.15), 0.25 + 1e-9);
  }
  std::size_t all = 0;
  forEachOccupiedWithin(g, 0.5, 0.2, 10.0, 40, [&](double, double) { ++all; });
  EXPECT_EQ(all, 11u) << "the wall's 10 and the 40 % cell at threshold 40; unknown never";
  forEachOccupiedWithin(g, 50.0, 50.0, 1.0, 50, [&](double, double) { ++all; });
  EXPECT_EQ(all, 11u) << "a disc off the grid visits nothing";
}

TEST(GridMap, ForEachClusterVisitsEachEightConnectedClusterOnce) {
  // Four clusters of walls: the diagonal pair touches at a corner only and is one; the
  // bottom-left pair, and the two corner cells on the right, stand apart.
  const GridMap g = draw({"#...#",  //
                          ".#...",  //
                          ".....",  //
                          "##..#"});
  std::vector<std::vector<int>> clusters;
  forEachCluster(g, [&](int i, int j) { return g.at(i, j) == 100; },
                 [&](const std::vector<int>& cells) { clusters.push_back(cells); });
  ASSERT_EQ(clusters.size(), 4u);
  std::vector<std::size_t> sizes;
  for (const auto& c : clusters) sizes.push_back(c.size());
  // Row-major from the bottom row: the bottom pair, the bottom-right cell, the diagonal pair, the top-right cell.
  EXPECT_EQ(sizes, (std::vector<std::size_t>{2, 1, 2, 1}));
  EXPECT_EQ(clusters[0].front(), g.index(0, 0)) << "a cluster starts at its first cell in row-major order";
  std::vector<int> all;
  for (const auto& c : clusters) all.insert(all.end(), c.begin(), c.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "no cell twice";
  std::size_t none = 0;
  forEachCluster(g, [](int, int) { return false; }, [&](const std::vector<int>&) { ++none; });
  EXPECT_EQ(none, 0u);
}
