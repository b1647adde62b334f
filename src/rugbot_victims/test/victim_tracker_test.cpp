// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/map_occlusion.h"
#include "rugbot_victims/victim_tracker.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rugbot_victims;

namespace {
Detection at(double x, double y, Source s = Source::kThermal, double confidence = 1.0, double t = 0.0) {
  Detection d;
  d.source = s;
  d.x = x;
  d.y = y;
  d.confidence = confidence;
  d.time = t;
  return d;
}

/** A detection seen by a camera at (view_x, view_y). */
Detection seen(double x, double y, double view_x, double view_y, double t = 0.0) {
  Detection d = at(x, y, Source::kThermal, 0.5, t);
  d.view_x = view_x;
  d.view_y = view_y;
  return d;
}

/** Every detection a victim at once, for the tests of what happens to victims. */
TrackerParams everyDetection() {
  TrackerParams p;
  p.min_detections = 1;
  return p;
}
}  // namespace

TEST(VictimTracker, MergesRepeatedDetectionsAndKeepsIdsStable) {
  VictimTracker t{TrackerParams{}};
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 50; ++i) {
    // The first detection of each is a candidate (min_detections 2); the second numbers it.
    EXPECT_EQ(t.add(at(2.0 + noise(rng), 1.0 + noise(rng), Source::kThermal, 0.5, i)), i == 0 ? 0u : 1u);
    EXPECT_EQ(t.add(at(-3.0 + noise(rng), 4.0 + noise(rng), Source::kMotion, 0.5, i)), i == 0 ? 0u : 2u);
  }
  ASSERT_EQ(t.victims().size(), 2u);
  const Victim& v = t.victims()[0];
  EXPECT_NEAR(v.x, 2.0, 0.03);
  EXPECT_NEAR(v.y, 1.0, 0.03);
  EXPECT_EQ(v.detections, 50u);
  EXPECT_DOUBLE_EQ(v.first_seen, 0.0);
  EXPECT_DOUBLE_EQ(v.last_seen, 49.0);
  EXPECT_GT(v.evidence[static_cast<int>(Source::kThermal)], 0.999);
  EXPECT_EQ(v.evidence[static_cast<int>(Source::kMotion)], 0.0);
}

TEST(VictimTracker, EvidenceCombinesPerSensor) {
  VictimTracker t{TrackerParams{}};
  t.add(at(0, 0, Source::kThermal, 0.5));
  t.add(at(0.1, 0, Source::kThermal, 0.5));
  t.add(at(0, 0.1, Source::kCo2, 0.2));
  const Victim& v = t.victims()[0];
  EXPECT_DOUBLE_EQ(v.evidence[static_cast<int>(Source::kThermal)], 0.75);
  EXPECT_DOUBLE_EQ(v.evidence[static_cast<int>(Source::kCo2)], 0.2);
}

TEST(VictimTracker, ConfirmedAndDiscardedVictimsAbsorbNewDetections) {
  VictimTracker t{everyDetection()};
  t.add(at(0, 0));
  t.add(at(5, 0));
  EXPECT_TRUE(t.confirm(1, true));
  EXPECT_TRUE(t.confirm(2, false));
  EXPECT_FALSE(t.confirm(3, true));
  EXPECT_EQ(t.add(at(0.3, 0)), 1u);
  EXPECT_EQ(t.add(at(5.2, 0.2)), 2u);
  EXPECT_EQ(t.find(1)->state, VictimState::kConfirmed);
  EXPECT_EQ(t.find(2)->state, VictimState::kDiscarded);
  EXPECT_EQ(t.add(at(2.5, 0)), 3u);  // in between, beyond 0.5 m of both: a new victim
  EXPECT_EQ(t.find(3)->state, VictimState::kPending);
}

TEST(VictimTracker, JoinsTheNearestVictim) {
  VictimTracker t{everyDetection()};
  t.add(at(0, 0));
  t.add(at(0.9, 0));
  EXPECT_EQ(t.add(at(0.6, 0)), 2u);
}

TEST(VictimTracker, RejectsBadMergeDistance) {
  TrackerParams p;
  p.merge_distance = -1.0;
  EXPECT_THROW(VictimTracker{p}, std::invalid_argument);
  p = TrackerParams{};
  p.min_detections = 0;
  EXPECT_THROW(VictimTracker{p}, std::invalid_argument);
  p = TrackerParams{};
  p.sight_depth = -0.5;
  EXPECT_THROW(VictimTracker{p}, std::invalid_argument);
  p.sight_depth = 0.0 / 0.0;
  EXPECT_THROW(VictimTracker{p}, std::invalid_argument);
}

// The team site's false reports: a victim seen past a wall's end, or at its image's edge, was
// placed a second time 0.7-0.9 m off on the camera's line of sight, on the wall beyond it or on
// the wall's end in front, and made a second victim.
TEST(VictimTracker, ABlobPlacedElsewhereOnAVictimsLineOfSightIsThatVictim) {
  VictimTracker t{TrackerParams{}};
  t.add(seen(2.0, 0.0, 0.0, 0.0, 1.0));
  ASSERT_EQ(t.add(seen(2.0, 0.0, 0.0, 0.0, 1.2)), 1u);
  EXPECT_EQ(t.add(seen(2.9, 0.1, 0.0, 0.0, 2.0)), 1u) << "on the wall 0.9 m beyond it";
  EXPECT_EQ(t.add(seen(1.3, -0.05, 0.0, 0.0, 2.2)), 1u) << "on a wall's end 0.7 m in front of it";
  ASSERT_EQ(t.victims().size(), 1u);
  const Victim& v = t.victims()[0];
  EXPECT_DOUBLE_EQ(v.x, 2.0) << "the misplaced blobs leave its place alone";
  EXPECT_DOUBLE_EQ(v.y, 0.0);
  EXPECT_EQ(v.detections, 4u);
  EXPECT_DOUBLE_EQ(v.last_seen, 2.2);
  EXPECT_NEAR(v.evidence[static_cast<int>(Source::kThermal)], 1.0 - std::pow(0.5, 4), 1e-12);
}

TEST(VictimTracker, AVictimElsewhereIsNotTakenForOneOnTheLineOfSight) {
  // Victim 1 at (2, 0); a blob at `blob`, seen from `view`, twice: 2u when that is a second victim.
  auto second = [](double blob_x, double blob_y, double view_x, double view_y, bool with_view = true,
                   double sight_depth = TrackerParams{}.sight_depth) {
    TrackerParams p;
    p.sight_depth = sight_depth;
    VictimTracker t{p};
    t.add(seen(2.0, 0.0, 0.0, 0.0));
    t.add(seen(2.0, 0.0, 0.0, 0.0));
    const Detection d = with_view ? seen(blob_x, blob_y, view_x, view_y) : at(blob_x, blob_y);
    t.add(d);
    return t.add(d);
  };
  EXPECT_EQ(second(2.9, 0.1, 0.0, 0.0), 1u) << "the rule itself";
  EXPECT_EQ(second(2.9, 0.1, 2.9, -3.0), 2u) << "seen from the side: the victim is 0.9 m across the line";
  EXPECT_EQ(second(3.5, 0.0, 0.0, 0.0), 2u) << "1.5 m beyond it, farther than sight_depth: a second victim";
  EXPECT_EQ(second(1.0, 0.0, 1.5, 0.0), 2u) << "the victim is behind the camera";
  EXPECT_EQ(second(2.9, 0.1, 0.0, 0.0, false), 2u) << "no view";
  EXPECT_EQ(second(2.9, 0.1, 0.0, 0.0, true, 0.0), 2u) << "the rule off";
}

// A single motion blob on a wall made a victim, and a stop for the operator's answer, in one of
// every two missions in the yellow arena.
// A body's far end first detected 0.6 m from the victim's mean, then nearer: when that place
// is seen often enough to be a victim, it is within merge_distance of one, and joins it.
TEST(VictimTracker, ACandidateThatDriftedNearAVictimJoinsIt) {
  VictimTracker t{TrackerParams{}};
  t.add(at(0.0, 0.0, Source::kThermal, 0.5, 1.0));
  ASSERT_EQ(t.add(at(0.0, 0.0, Source::kThermal, 0.5, 1.2)), 1u);
  EXPECT_EQ(t.add(at(0.6, 0.0, Source::kThermal, 0.5, 2.0)), 0u) << "beyond 0.5 m: a candidate";
  // Nearer the candidate than the victim: it joins the candidate, whose mean (0.475) is then
  // within 0.5 m of victim 1.
  EXPECT_EQ(t.add(at(0.35, 0.0, Source::kThermal, 0.5, 2.2)), 1u);
  ASSERT_EQ(t.victims().size(), 1u);
  EXPECT_EQ(t.victims()[0].detections, 4u);
  EXPECT_NEAR(t.victims()[0].x, 0.2375, 1e-9) << "the mean of all four";
  EXPECT_DOUBLE_EQ(t.victims()[0].last_seen, 2.2);
  EXPECT_NEAR(t.victims()[0].evidence[static_cast<int>(Source::kThermal)], 1.0 - std::pow(0.5, 4), 1e-12);
}

TEST(VictimTracker, OneDetectionAloneIsNoVictim) {
  VictimTracker t{TrackerParams{}};  // min_detections 2
  EXPECT_EQ(t.add(at(0.0, 0.0, Source::kMotion, 0.8, 1.0)), 0u) << "a candidate";
  EXPECT_EQ(t.add(at(3.0, 0.0, Source::kThermal, 0.5, 2.0)), 0u);
  EXPECT_TRUE(t.victims().empty());
  EXPECT_EQ(t.support(Source::kCo2, 0.0, 0.0, 1.5, 0.5, 2.5), 0u) << "CO2 strengthens victims, not candidates";
  EXPECT_FALSE(t.confirm(1, true)) << "nothing to confirm yet";
  // Seen again: the candidate at 3 m becomes victim 1, with both detections in it.
  EXPECT_EQ(t.add(at(3.2, 0.0, Source::kThermal, 0.5, 3.0)), 1u);
  ASSERT_EQ(t.victims().size(), 1u);
  const Victim& v = t.victims()[0];
  EXPECT_NEAR(v.x, 3.1, 1e-9);
  EXPECT_EQ(v.detections, 2u);
  EXPECT_DOUBLE_EQ(v.first_seen, 2.0);
  EXPECT_DOUBLE_EQ(v.last_seen, 3.0);
  EXPECT_DOUBLE_EQ(v.evidence[static_cast<int>(Source::kThermal)], 0.75);
  EXPECT_EQ(v.state, VictimState::kPending);
  // A detection near the victim joins it; one nearer a remaining candidate than the victim joins that.
  EXPECT_EQ(t.add(at(3.4, 0.0)), 1u);
  EXPECT_EQ(t.add(at(0.2, 0.0, Source::kMotion, 0.8, 4.0)), 2u) << "the wall blob's place, seen twice";
  EXPECT_NEAR(t.find(2)->x, 0.1, 1e-9);
}

namespace rugbot_victims {
TEST(VictimTracker, Co2SupportsNearbyVictimsButCreatesNone) {
  VictimTracker t{everyDetection()};
  EXPECT_EQ(t.support(Source::kCo2, 0.0, 0.0, 1.5, 0.5, 1.0), 0u);
  EXPECT_TRUE(t.victims().empty()) << "CO2 alone is no victim";
  Detection d;
  d.x = 1.0;
  t.add(d);
  d.x = 4.0;
  t.add(d);
  EXPECT_EQ(t.support(Source::kCo2, 0.0, 0.0, 1.5, 0.5, 2.0), 1u);
  EXPECT_DOUBLE_EQ(t.victims()[0].evidence[2], 0.5);
  EXPECT_DOUBLE_EQ(t.victims()[1].evidence[2], 0.0);
  t.support(Source::kCo2, 0.0, 0.0, 1.5, 0.5, 3.0);
  EXPECT_DOUBLE_EQ(t.victims()[0].evidence[2], 0.75);  // 1 - (1 - 0.5)^2
  EXPECT_DOUBLE_EQ(t.victims()[0].last_seen, 3.0);
}
}  // namespace rugbot_victims

TEST(MapOcclusion, HowFarADetectionLiesBeyondTheFirstWallOnItsLineOfSight) {
  // A 4 x 2 m map at 5 cm, a wall along x = 2 (cells 40, 41), the camera at (0.5, 1).
  OccupancyView grid;
  grid.width = 80;
  grid.height = 40;
  grid.cells.assign(80 * 40, 0);
  for (int j = 0; j < 40; ++j) grid.cells[j * 80 + 40] = grid.cells[j * 80 + 41] = 100;
  EXPECT_DOUBLE_EQ(depthBehindOccupied(grid, 0.5, 1.0, 1.7, 1.0), 0.0) << "a victim before the wall";
  EXPECT_NEAR(depthBehindOccupied(grid, 0.5, 1.0, 3.0, 1.0), 3.0 - 2.025, 0.03) << "one placed beyond it";
  EXPECT_NEAR(depthBehindOccupied(grid, 0.5, 1.0, 2.05, 1.0), 0.025, 0.03) << "one on the wall's face";
  grid.cells[20 * 80 + 40] = grid.cells[20 * 80 + 41] = -1;  // unknown is no wall
  EXPECT_DOUBLE_EQ(depthBehindOccupied(grid, 0.5, 1.0, 3.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(depthBehindOccupied(grid, -5.0, 1.0, 3.0, 1.0), 0.0) << "the camera off the map";
  EXPECT_DOUBLE_EQ(depthBehindOccupied(grid, 0.0 / 0.0, 1.0, 3.0, 1.0), 0.0) << "the camera not known";
  EXPECT_DOUBLE_EQ(depthBehindOccupied(OccupancyView(), 0.5, 1.0, 3.0, 1.0), 0.0) << "no map yet";
}
