// SPDX-License-Identifier: BSD-3-Clause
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
}  // namespace

TEST(VictimTracker, MergesRepeatedDetectionsAndKeepsIdsStable) {
  VictimTracker t{TrackerParams{}};
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(t.add(at(2.0 + noise(rng), 1.0 + noise(rng), Source::kThermal, 0.5, i)), 1u);
    EXPECT_EQ(t.add(at(-3.0 + noise(rng), 4.0 + noise(rng), Source::kMotion, 0.5, i)), 2u);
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
  VictimTracker t{TrackerParams{}};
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
  VictimTracker t{TrackerParams{}};
  t.add(at(0, 0));
  t.add(at(0.9, 0));
  EXPECT_EQ(t.add(at(0.6, 0)), 2u);
}

TEST(VictimTracker, RejectsBadMergeDistance) {
  TrackerParams p;
  p.merge_distance = -1.0;
  EXPECT_THROW(VictimTracker{p}, std::invalid_argument);
}

namespace rugbot_victims {
TEST(VictimTracker, Co2SupportsNearbyVictimsButCreatesNone) {
  VictimTracker t{TrackerParams()};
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
