// SPDX-License-Identifier: BSD-3-Clause
// A ramp's crest and foot against a ditch's edge and a step's face, as the inclined laser's
// heights meet the slope filter scan by scan (10 Hz, the robot at 0.2 m/s: 2 cm a scan).
#include <gtest/gtest.h>

#include <functional>

#include "rugbot_perception/slope_filter.h"

using namespace rugbot_perception;

namespace {

/** The hazards Eq. (1) gives for one height across every beam (positive: rise, negative: fall). */
InclinedHazards seen(double height, const InclinedLaserParams& b) {
  InclinedHazards h;
  auto ramp = [](double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); };
  const double o = height > 0 ? ramp(height, b.obstacle_min, b.obstacle_max) : 0.0;
  const double f = height < 0 ? ramp(-height, b.fall_min, b.fall_max) : 0.0;
  h.obstacle_front = h.obstacle_left = h.obstacle_right = o;
  h.fall_front = h.fall_left = h.fall_right = f;
  h.obstacle = height >= b.obstacle_min;
  h.ditch = -height >= b.fall_min;
  h.highest = std::max(height, 0.0);
  h.deepest = std::max(-height, 0.0);
  return h;
}

/** Drives `metres` at 2 cm a scan with the height `at(travel)` and returns the last scan's hazards. */
InclinedHazards drive(SlopeFilter* filter, double* travel, double metres, const std::function<double(double)>& at,
                      const InclinedLaserParams& b, bool* ever_ditch = nullptr, bool* ever_obstacle = nullptr) {
  InclinedHazards h;
  for (double end = *travel + metres; *travel < end - 1e-9; *travel += 0.02) {
    h = seen(at(*travel), b);
    filter->apply(*travel, &h);
    if (ever_ditch) *ever_ditch = *ever_ditch || h.ditch;
    if (ever_obstacle) *ever_obstacle = *ever_obstacle || h.obstacle;
  }
  return h;
}

}  // namespace

TEST(SlopeFilter, ARampsCrestIsNoDitchAndItsFootNoStep) {
  const InclinedLaserParams b;
  SlopeFilter filter(SlopeParams(), b);
  double travel = 0.0;
  bool ditch = false, obstacle = false;
  // Level on a plateau: the beams' line passes its edge at 1 m; beyond it the ramp falls at 15 deg.
  const double g = std::tan(15.0 * M_PI / 180.0);
  drive(&filter, &travel, 1.3, [&](double t) { return t < 1.0 ? 0.0 : -g * (t - 1.0); }, b, &ditch);
  EXPECT_FALSE(ditch) << "an 8 cm fall that grew by the gradient is the ramp down";
  EXPECT_TRUE(filter.fallingSlope());
  // Pitched down the ramp, the floor at its foot rises ahead of the robot's plane as it goes on.
  travel = 10.0;
  drive(&filter, &travel, 0.3, [&](double) { return 0.0; }, b);
  drive(&filter, &travel, 0.3, [&](double t) { return g * (t - 10.3); }, b, nullptr, &obstacle);
  EXPECT_FALSE(obstacle);
  EXPECT_TRUE(filter.risingSlope());
}

TEST(SlopeFilter, ADitchsEdgeAndAStepsFaceStayWhatTheyAre) {
  const InclinedLaserParams b;
  SlopeFilter filter(SlopeParams(), b);
  double travel = 0.0;
  // A ditch 0.3 m deep: the fall appears within one scan.
  InclinedHazards h = drive(&filter, &travel, 1.2, [](double t) { return t < 1.0 ? 0.0 : -0.3; }, b);
  EXPECT_TRUE(h.ditch);
  EXPECT_DOUBLE_EQ(h.fall_front, 1.0);
  // A 10 cm drop, harmless by Remark 3.2 but a drop: still a ditch, and still one while it grows.
  h = drive(&filter, &travel, 0.5, [](double) { return 0.0; }, b);
  EXPECT_FALSE(h.ditch);
  h = drive(&filter, &travel, 0.3, [&](double t) { return -0.10 - 0.2 * (t - (travel - 0.3)); }, b);
  EXPECT_TRUE(h.ditch);
  EXPECT_FALSE(filter.fallingSlope());
  // A 10 cm step's face: an obstacle.
  h = drive(&filter, &travel, 0.5, [](double) { return 0.0; }, b);
  h = drive(&filter, &travel, 0.1, [](double) { return 0.10; }, b);
  EXPECT_TRUE(h.obstacle);
  EXPECT_NEAR(h.obstacle_front, 0.7, 1e-9);
}

TEST(SlopeFilter, WhatAppearsWithoutTravelOrBeyondTheBandsIsNeverASlope) {
  const InclinedLaserParams b;
  SlopeFilter filter(SlopeParams(), b);
  double travel = 0.0;
  drive(&filter, &travel, 0.2, [](double) { return 0.0; }, b);
  // Turning in place at a drop's edge: the fall grows while odometry's path stays put.
  for (double fall = 0.0; fall < 0.12; fall += 0.01) {
    InclinedHazards h = seen(-fall, b);
    filter.apply(travel, &h);
    EXPECT_EQ(h.ditch, fall >= b.fall_min - 1e-9) << fall;
  }
  // A gradient steeper than 20 deg (0.45 a metre) is a drop.
  drive(&filter, &travel, 0.2, [](double) { return 0.0; }, b);
  const double start = travel;
  InclinedHazards h = drive(&filter, &travel, 0.3, [&](double t) { return -0.45 * (t - start); }, b);
  EXPECT_TRUE(h.ditch);
  // No floor at all is never a slope; nor is a blind scan filtered.
  h = seen(-0.05, b);
  h.deepest = 1.0 / 0.0;
  filter.apply(travel + 1.0, &h);
  EXPECT_TRUE(h.ditch);
  InclinedHazards blind = seen(0.05, b);
  blind.blind = true;
  filter.apply(travel + 2.0, &blind);
  EXPECT_TRUE(blind.obstacle);
  SlopeParams bad;
  bad.max_slope = 1.5;
  EXPECT_THROW(SlopeFilter(bad, b), std::invalid_argument);
  bad = SlopeParams();
  bad.flat = 0.0;
  EXPECT_THROW(SlopeFilter(bad, b), std::invalid_argument);
}
