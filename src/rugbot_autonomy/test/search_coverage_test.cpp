// SPDX-License-Identifier: BSD-3-Clause
// Where the victim cameras have looked, and the frontier planner sent where they have not.
#include "rugbot_autonomy/search_coverage.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rugbot_autonomy/frontier_planner.h"
#include "test_grids.h"

using namespace rugbot_autonomy;
using rugbot_autonomy::testing::draw;
using rugbot_autonomy::testing::smallPlanner;

namespace {
/** A 3 x 1 m room, fully mapped, with a wall stub (i = 12, j = 2..5) in it. */
GridMap roomWithStub() {
  std::vector<std::string> rows(11, "#............................#");
  rows.front() = rows.back() = std::string(30, '#');
  for (int j = 2; j <= 5; ++j) rows[static_cast<std::size_t>(10 - j)][12] = '#';
  return draw(rows);
}

/** The centre of cell (i, j) of a 0.1 m grid at the origin. */
double c(int i) { return (i + 0.5) * 0.1; }

SearchCoverageParams narrow() {
  SearchCoverageParams p;
  p.range = 2.0;
  p.fov = 0.785;
  p.footprint_radius = 0.15;
  p.victim_radius = 0.0;  // the mask is what was looked at, cell for cell
  return p;
}

/** A room (i, j = 1..8) and a 0.6 m wide dead-end corridor east of it (j = 2..7, to i = 38). */
GridMap roomAndCorridor() {
  std::vector<std::string> rows;
  rows.push_back(std::string(40, '#'));
  rows.push_back("#........" + std::string(31, '#'));
  for (int k = 0; k < 6; ++k) rows.push_back("#" + std::string(38, '.') + "#");
  rows.push_back("#........" + std::string(31, '#'));
  rows.push_back(std::string(40, '#'));
  return draw(rows);
}

}  // namespace

TEST(SearchCoverage, ACameraSeesWhatIsInItsViewUpToTheFirstWall) {
  const GridMap g = roomWithStub();
  SearchCoverage coverage(narrow());
  coverage.look(g, Pose2D{c(3), c(5), 0.0});  // facing +x, along row 5 into the stub
  EXPECT_TRUE(coverage.searched(g, c(8), c(5))) << "ahead, before the stub";
  EXPECT_TRUE(coverage.searched(g, c(20), c(8))) << "ahead, past the stub's top, 1.7 m off";
  EXPECT_FALSE(coverage.searched(g, c(15), c(5))) << "in the stub's shadow";
  EXPECT_FALSE(coverage.searched(g, c(24), c(8))) << "2.1 m off, beyond the range";
  EXPECT_FALSE(coverage.searched(g, c(6), c(9))) << "53 deg to the side, outside the view";
  EXPECT_TRUE(coverage.searched(g, c(2), c(5))) << "within the footprint, behind";
  EXPECT_FALSE(coverage.searched(g, c(1), c(5))) << "behind, beyond the footprint";
  EXPECT_FALSE(coverage.searched(g, c(12), c(4))) << "the stub itself is a wall, not searched";
}

TEST(SearchCoverage, UnknownSpaceBlocksTheView) {
  GridMap g = roomWithStub();
  for (int j = 1; j <= 9; ++j) g.cells[static_cast<std::size_t>(g.index(16, j))] = -1;  // an unmapped strip
  SearchCoverage coverage(narrow());
  coverage.look(g, Pose2D{c(3), c(8), 0.0});
  EXPECT_TRUE(coverage.searched(g, c(15), c(8)));
  EXPECT_FALSE(coverage.searched(g, c(16), c(8))) << "unknown is not seen";
  EXPECT_FALSE(coverage.searched(g, c(18), c(8))) << "nor what lies behind it: it may be a wall";
}

TEST(SearchCoverage, TheMaskLeavesWhatWasNotLookedAtUnexplored) {
  GridMap g = roomWithStub();
  g.cells[static_cast<std::size_t>(g.index(28, 9))] = -1;
  SearchCoverage coverage(narrow());
  coverage.look(g, Pose2D{c(3), c(5), 0.0});
  const GridMap known = coverage.mask(g, g);
  ASSERT_EQ(known.cells.size(), g.cells.size());
  EXPECT_EQ(known.at(8, 5), 0) << "looked at: stays free";
  EXPECT_EQ(known.at(15, 5), -1) << "free, not looked at: unexplored";
  EXPECT_EQ(known.at(12, 4), 100) << "walls stay walls";
  EXPECT_EQ(known.at(0, 0), 100);
  EXPECT_EQ(known.at(28, 9), -1) << "unknown stays unknown";
  int looked = 0;
  for (int8_t v : known.cells) looked += v == 0 ? 1 : 0;
  EXPECT_EQ(static_cast<std::size_t>(looked), coverage.cells());
  EXPECT_THROW(coverage.mask(g, GridMap{}), std::invalid_argument);
  coverage.clear();
  EXPECT_EQ(coverage.mask(g, g).at(8, 5), -1) << "cleared: searched again";
}

TEST(SearchCoverage, AGrowingMapKeepsWhatWasSeen) {
  const GridMap g = roomWithStub();
  SearchCoverage coverage(narrow());
  coverage.look(g, Pose2D{c(3), c(5), 0.0});
  // The SLAM map grows by a column on the left: the same places, other indices.
  GridMap grown;
  grown.resolution = g.resolution;
  grown.width = g.width + 1;
  grown.height = g.height;
  grown.origin_x = g.origin_x - g.resolution;
  grown.origin_y = g.origin_y;
  grown.cells.assign(static_cast<std::size_t>(grown.width * grown.height), -1);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) grown.cells[static_cast<std::size_t>(grown.index(i + 1, j))] = g.at(i, j);
  EXPECT_TRUE(coverage.searched(grown, c(8), c(5)));
  EXPECT_FALSE(coverage.searched(grown, c(15), c(5)));
  EXPECT_EQ(coverage.mask(grown, grown).at(9, 5), 0) << "cell (8, 5) of the old grid";
}

TEST(SearchCoverage, BadParametersAreRefused) {
  SearchCoverageParams p;
  p.range = 0.0;
  EXPECT_THROW(SearchCoverage{p}, std::invalid_argument);
  p = SearchCoverageParams{};
  p.fov = 7.0;
  EXPECT_THROW(SearchCoverage{p}, std::invalid_argument);
  p = SearchCoverageParams{};
  p.footprint_radius = -0.1;
  EXPECT_THROW(SearchCoverage{p}, std::invalid_argument);
  p = SearchCoverageParams{};
  p.victim_radius = -0.1;
  EXPECT_THROW(SearchCoverage{p}, std::invalid_argument);
}

// A victim is a body, not a point: centred within victim_radius of a looked-at cell, part of it
// was in view. Not through a wall, though.
TEST(SearchCoverage, AVictimNearALookedAtCellWouldHaveShownPartOfItself) {
  const GridMap g = roomWithStub();
  SearchCoverageParams p = narrow();
  p.victim_radius = 0.3;
  SearchCoverage coverage(p);
  coverage.look(g, Pose2D{c(3), c(5), 0.0});
  ASSERT_FALSE(coverage.searched(g, c(14), c(4)));
  const GridMap known = coverage.mask(g, g);
  EXPECT_EQ(known.at(8, 5), 0) << "looked at";
  EXPECT_EQ(known.at(3, 8), 0) << "0.3 m beside the footprint";
  EXPECT_EQ(known.at(1, 9), -1) << "0.4 m from the footprint";
  EXPECT_EQ(known.at(16, 2), -1) << "deep in the stub's shadow";
  EXPECT_EQ(known.at(12, 4), 100) << "the stub stays a wall";

  // Two rooms, one wall between: the cell just behind the wall is 0.2 m from a looked-at one.
  const GridMap two = draw({"############", "#.....#....#", "#.....#....#", "#.....#....#", "#.....#....#",
                            "#.....#....#", "############"});
  SearchCoverage other(p);
  other.look(two, Pose2D{c(3), c(3), 0.0});
  ASSERT_TRUE(other.searched(two, c(5), c(3)));
  EXPECT_EQ(other.mask(two, two).at(7, 3), -1) << "not through the wall";
}

// The lasers have mapped the corridor from the room, so frontier exploration is done; the cameras
// have not looked down it, so the search is not, until they have.
TEST(SearchCoverage, ThePlannerGoesToLookWhereTheCamerasHaveNot) {
  const GridMap g = roomAndCorridor();
  FrontierPlanner planner(smallPlanner());
  const Pose2D robot{c(4), c(4), M_PI};
  EXPECT_FALSE(planner.plan(g, robot.x, robot.y).found) << "no laser frontier is left";

  SearchCoverageParams p;
  p.range = 1.5;
  p.fov = 1.6;
  p.footprint_radius = 0.3;
  SearchCoverage coverage(p);
  for (double yaw : {M_PI, M_PI / 2, -M_PI / 2}) coverage.look(g, Pose2D{robot.x, robot.y, yaw});
  GridMap known = coverage.mask(g, g);
  FrontierPlan plan = planner.plan(g, robot.x, robot.y, 0.0, {}, &known);
  ASSERT_TRUE(plan.found) << "the corridor is not searched";
  EXPECT_GT(plan.goal.x, robot.x) << "east, towards it";

  // Down the corridor, looking ahead, as the robot drives it.
  for (double x = 0.6; x <= 3.3; x += 0.3) coverage.look(g, Pose2D{x, c(4), 0.0});
  known = coverage.mask(g, g);
  plan = planner.plan(g, 3.3, c(4), 0.0, {}, &known);
  EXPECT_FALSE(plan.found) << "all looked at; goal " << plan.goal.x << ", " << plan.goal.y;
  EXPECT_EQ(plan.frontiers, 0);
}
