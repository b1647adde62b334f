// SPDX-License-Identifier: BSD-3-Clause
// Eq. (1) and Remark 3.2 with values worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rugbot_perception/inclined_laser_hazards.h"
#include "rugbot_perception/situation_builder.h"

namespace rugbot_perception {
namespace {

constexpr double kTilt = 77.0 * M_PI / 180.0;
constexpr double kHeight = 0.40;

/** A 682-beam, 240 deg scan seeing flat ground at every used beam. */
LaserScan flatScan(double pitch = 0.0) {
  LaserScan s;
  s.angle_min = static_cast<float>(-120.0 * M_PI / 180.0);
  s.angle_increment = static_cast<float>(240.0 * M_PI / 180.0 / 681.0);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  s.ranges.assign(682, NAN);
  for (int i = 0; i < 682; ++i) {
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    if (std::abs(a) < 1.2) s.ranges[i] = static_cast<float>(kHeight / (std::cos(a) * std::sin(kTilt + pitch)));
  }
  return s;
}

/** Beam index of angle a (the nearest one). */
int beam(const LaserScan& s, double a) { return static_cast<int>(std::lround((a - s.angle_min) / s.angle_increment)); }

/** The range at which beam i sees ground of height h (positive up). */
float rangeFor(const LaserScan& s, int i, double h, double pitch = 0.0) {
  const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
  return static_cast<float>((kHeight - h) / (std::cos(a) * std::sin(kTilt + pitch)));
}

/** Beams centre-2..centre+2 (what the 5-beam median needs) see ground of height h. */
void setPatch(LaserScan* s, int centre, double h, double pitch = 0.0) {
  for (int i = centre - 2; i <= centre + 2; ++i) s->ranges[i] = rangeFor(*s, i, h, pitch);
}

/** Beams centre-2..centre+2 read r. */
void setPatchRange(LaserScan* s, int centre, float r) {
  for (int i = centre - 2; i <= centre + 2; ++i) s->ranges[i] = r;
}

InclinedLaserHazards hazards() { return InclinedLaserHazards(InclinedLaserParams(), InclinedLaserMount{kHeight, kTilt}); }

TEST(InclinedLaser, FlatGroundIsHeightZeroAndNoHazard) {
  const LaserScan s = flatScan();
  const auto h = hazards().heights(s, 0.0);
  int used = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    if (std::abs(a) > 50 * M_PI / 180) {
      EXPECT_TRUE(std::isnan(h[i])) << "beam " << i << " outside -50..50 deg is not used";
      continue;
    }
    EXPECT_NEAR(h[i], 0.0, 1e-6);
    ++used;
  }
  EXPECT_EQ(used, 284);  // 100 deg of 240 over 681 increments, both ends in
  const InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_FALSE(z.obstacle || z.ditch);
}

TEST(InclinedLaser, ObstacleAndFallSeveritiesByRemark32) {
  LaserScan s = flatScan();
  const int front = beam(s, 0.0), left = beam(s, 0.5), right = beam(s, -0.5);
  setPatch(&s, front, 0.08);   // 8 cm step up: (0.08 - 0.03) / 0.10 = 0.5
  setPatch(&s, left, -0.11);   // 11 cm drop: (0.11 - 0.04) / 0.14 = 0.5
  setPatch(&s, right, 0.02);   // 2 cm: below h_l^o, ignored
  const InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_NEAR(z.obstacle_front, 0.5, 1e-5);
  EXPECT_NEAR(z.fall_left, 0.5, 1e-5);
  EXPECT_DOUBLE_EQ(z.obstacle_right, 0.0);
  EXPECT_DOUBLE_EQ(z.fall_front, 0.0);
  EXPECT_TRUE(z.obstacle);
  EXPECT_TRUE(z.ditch);
  setPatch(&s, front, 0.20);  // beyond h_u^o
  setPatch(&s, left, -0.30);  // beyond h_u^f
  const InclinedHazards big = hazards().compute(s, 0.0);
  EXPECT_DOUBLE_EQ(big.obstacle_front, 1.0);
  EXPECT_DOUBLE_EQ(big.fall_left, 1.0);
}

// The crest of worlds/test/ramp_passage.world (measured in the simulator): level on the plateau,
// the side beams pass over the ramp's open side and meet the room's floor 0.2 m below, 0.73 m out.
TEST(InclinedLaser, AFallBesideTheWayIsASideSeverityNotADitch) {
  LaserScan s = flatScan();
  const int side = beam(s, 0.85);  // 48.7 deg: on flat ground 0.47 m out, at 0.2 m down 0.70 m
  setPatch(&s, side, -0.20);
  InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_DOUBLE_EQ(z.fall_left, 1.0) << "the drop is still shown on its side";
  EXPECT_FALSE(z.ditch) << "a drop 0.7 m beside the centre line is not in the way";
  EXPECT_NEAR(z.deepest, 0.0, 1e-6);
  const int near = beam(s, 0.5);  // 28.6 deg: at 0.2 m down 0.37 m out, under the track
  setPatch(&s, near, -0.20);
  z = hazards().compute(s, 0.0);
  EXPECT_TRUE(z.ditch);
  EXPECT_NEAR(z.deepest, 0.20, 1e-5);
  s = flatScan();
  setPatchRange(&s, side, INFINITY);  // no floor at all out there: where flat ground was, 0.47 m out
  EXPECT_FALSE(hazards().compute(s, 0.0).ditch);
  InclinedLaserParams wide;
  wide.swath_half_width = 0.8;  // a wider robot has that drop in its way
  EXPECT_TRUE(InclinedLaserHazards(wide, InclinedLaserMount{kHeight, kTilt}).compute(s, 0.0).ditch);
}

TEST(InclinedLaser, NoFloorIsAFallTooCloseIsAnObstacleNaNIsIgnored) {
  LaserScan s = flatScan();
  setPatchRange(&s, beam(s, 0.0), INFINITY);
  setPatchRange(&s, beam(s, 0.4), -INFINITY);
  setPatchRange(&s, beam(s, -0.4), NAN);
  const InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_DOUBLE_EQ(z.fall_front, 1.0);
  EXPECT_DOUBLE_EQ(z.obstacle_left, 1.0);
  EXPECT_DOUBLE_EQ(z.obstacle_right, 0.0);
  EXPECT_DOUBLE_EQ(z.fall_right, 0.0);
  EXPECT_FALSE(z.blind);
}

TEST(InclinedLaser, OneNoisyBeamIsNoHazardTwoAreFilteredThreeAreSeen) {
  LaserScan s = flatScan();
  const int front = beam(s, 0.0);
  s.ranges[front] = rangeFor(s, front, 0.10);      // a lone 10 cm spike: noise
  s.ranges[front + 40] = rangeFor(s, front + 40, -0.15);
  InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_FALSE(z.obstacle || z.ditch) << "single beams must not raise hazards";
  s.ranges[front + 1] = rangeFor(s, front + 1, 0.10);
  z = hazards().compute(s, 0.0);
  EXPECT_FALSE(z.obstacle) << "two of five is not a majority";
  s.ranges[front + 2] = rangeFor(s, front + 2, 0.10);  // three neighbours: the median sees it
  z = hazards().compute(s, 0.0);
  EXPECT_TRUE(z.obstacle);
  EXPECT_NEAR(z.obstacle_front, 0.7, 1e-5);  // (0.10 - 0.03) / 0.10
  InclinedLaserParams raw;
  raw.median_beams = 1;  // the filter off: every beam counts
  s = flatScan();
  s.ranges[front] = rangeFor(s, front, 0.10);
  EXPECT_NEAR(InclinedLaserHazards(raw, InclinedLaserMount{kHeight, kTilt}).compute(s, 0.0).obstacle_front, 0.7, 1e-5);
}

TEST(InclinedLaser, ADirectionWithoutUsableBeamsIsBlockedNotFree) {
  LaserScan s = flatScan();
  for (int i = 0; i < 682; ++i)
    if (s.angle_min + i * s.angle_increment > 0.2) s.ranges[i] = NAN;  // the left is blind
  const InclinedHazards z = hazards().compute(s, 0.0);
  EXPECT_TRUE(z.blind);
  EXPECT_TRUE(z.obstacle);
  EXPECT_DOUBLE_EQ(z.obstacle_left, 1.0);
  EXPECT_DOUBLE_EQ(z.obstacle_front, 0.0);
  LaserScan empty = s;
  empty.ranges.clear();
  const InclinedHazards none = hazards().compute(empty, 0.0);
  EXPECT_TRUE(none.blind);
  EXPECT_DOUBLE_EQ(none.obstacle_front, 1.0);
}

TEST(InclinedLaser, PitchCompensationSeesLevelGroundAsFlat) {
  // Nose up 15 deg over level ground ahead (the front on a step, say): the beams meet the floor
  // with the tilt reduced by 15 deg. Without the gyro's pitch that reads as a drop.
  const double pitch = -15.0 * M_PI / 180.0;
  const LaserScan s = flatScan(pitch);
  const InclinedHazards compensated = hazards().compute(s, pitch);
  EXPECT_FALSE(compensated.ditch || compensated.obstacle);
  const auto h0 = hazards().heights(s, 0.0)[beam(s, 0.0)];
  // h = 0.40 - 0.40 sin(77) / sin(62) = -0.0414: a 4 cm "fall" without the gyro.
  EXPECT_NEAR(h0, kHeight - kHeight * std::sin(kTilt) / std::sin(kTilt + pitch), 1e-6);
  EXPECT_LT(h0, -0.04);
}

TEST(InclinedLaser, FlatGroundCalibrationAbsorbsMountErrorsAndSurvivesAFile) {
  // The laser is really 1 cm lower than the URDF says: every beam reads a 1 cm "fall".
  LaserScan s = flatScan();
  for (auto& r : s.ranges)
    if (std::isfinite(r)) r *= static_cast<float>((kHeight - 0.0) / kHeight);
  InclinedLaserHazards h(InclinedLaserParams(), InclinedLaserMount{kHeight + 0.01, kTilt});
  const int front = beam(s, 0.0);
  EXPECT_NEAR(h.heights(s, 0.0)[front], 0.01, 1e-5);
  h.setCalibration(InclinedLaserHazards::calibrate(h, {s, s, s}, 0.0));
  EXPECT_NEAR(h.heights(s, 0.0)[front], 0.0, 1e-6);
  const std::string path = ::testing::TempDir() + "inclined_calibration.txt";
  h.saveCalibration(path);
  InclinedLaserHazards loaded(InclinedLaserParams(), InclinedLaserMount{kHeight + 0.01, kTilt});
  loaded.loadCalibration(path);
  ASSERT_EQ(loaded.calibration().size(), 682u);
  EXPECT_NEAR(loaded.heights(s, 0.0)[front], 0.0, 1e-6);
  // A calibration for another beam count is not applied.
  LaserScan other = s;
  other.ranges.resize(500);
  EXPECT_NEAR(loaded.heights(other, 0.0)[front], 0.01, 1e-5);
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("0.001\nbanana\n", f);
  std::fclose(f);
  EXPECT_THROW(loaded.loadCalibration(path), std::runtime_error);
}

TEST(InclinedLaser, OverridesFrontLaserOnlyWhereMoreCriticalAndFallsAreDitches) {
  SituationBuilder builder{SituationParams()};
  Situation s = builder.empty();
  FrontSeverities front;
  front.front = 0.7;
  front.left = 0.1;
  front.obstacle = true;
  SituationBuilder::applyFrontLaser(front, &s);
  InclinedHazards h;
  h.obstacle_front = 0.4;  // less critical: the front laser's 0.7 stays
  h.obstacle_left = 0.6;   // more critical: overrides 0.1
  h.fall_right = 0.8;
  h.ditch = true;
  SituationBuilder::applyInclinedLaser(h, &s);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle][Direction::kFront], 0.7);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle][Direction::kLeft], 0.6);
  EXPECT_DOUBLE_EQ(s[Flag::kObstacle][Direction::kRight], 0.0) << "a fall is not an obstacle";
  EXPECT_TRUE(s[Flag::kDitch].set);
  EXPECT_DOUBLE_EQ(s[Flag::kDitch][Direction::kRight], 0.8);
  EXPECT_DOUBLE_EQ(s[Flag::kDitch].severity, 0.8);
}

TEST(InclinedLaser, RefusesBadParameters) {
  InclinedLaserParams p;
  p.obstacle_max = 0.01;
  EXPECT_THROW(InclinedLaserHazards(p, InclinedLaserMount()), std::invalid_argument);
  p = InclinedLaserParams();
  p.max_beam_angle = 2.0;
  EXPECT_THROW(InclinedLaserHazards(p, InclinedLaserMount()), std::invalid_argument);
  p = InclinedLaserParams();
  p.median_beams = 4;
  EXPECT_THROW(InclinedLaserHazards(p, InclinedLaserMount()), std::invalid_argument);
  p = InclinedLaserParams();
  p.swath_half_width = 0.0;
  EXPECT_THROW(InclinedLaserHazards(p, InclinedLaserMount()), std::invalid_argument);
}

}  // namespace
}  // namespace rugbot_perception
