// SPDX-License-Identifier: BSD-3-Clause
// Steep obstacles in clouds ray-cast from the SwissRanger's mount onto small scenes: a lying
// victim's torso and a wall count, the floor, a 15 deg ramp and a 10 cm step do not, with depth
// noise (seeded).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_perception {
namespace {

struct Box {
  double min_x, min_y, min_z, max_x, max_y, max_z;
  bool near(const Point3& p, double tol) const {
    return p.x > min_x - tol && p.x < max_x + tol && p.y > min_y - tol && p.y < max_y + tol && p.z > min_z - tol &&
           p.z < max_z + tol;
  }
};

/** A floor at z = 0, boxes, and optionally a ramp rising at `ramp_deg` from x = `ramp_x`. */
struct Scene {
  std::vector<Box> boxes;
  double ramp_x = 1e9, ramp_deg = 15.0;

  /** The first hit along o + t d, or infinity. */
  double cast(const Point3& o, const Point3& d) const {
    double best = std::numeric_limits<double>::infinity();
    if (d.z < 0.0) best = -o.z / d.z;  // the floor
    // The ramp: z = (x - ramp_x) tan(a) for x > ramp_x.
    const double k = std::tan(ramp_deg * M_PI / 180.0), denom = d.z - k * d.x;
    if (std::abs(denom) > 1e-12) {
      const double t = (k * (o.x - ramp_x) - o.z) / denom;
      if (t > 0.0 && o.x + t * d.x > ramp_x) best = std::min(best, t);
    }
    for (const Box& b : boxes) {  // slab test
      double t0 = 0.0, t1 = best;
      const double os[] = {o.x, o.y, o.z}, ds[] = {d.x, d.y, d.z}, lo[] = {b.min_x, b.min_y, b.min_z},
                   hi[] = {b.max_x, b.max_y, b.max_z};
      bool hit = true;
      for (int i = 0; i < 3 && hit; ++i) {
        if (std::abs(ds[i]) < 1e-12) {
          hit = os[i] >= lo[i] && os[i] <= hi[i];
          continue;
        }
        double a = (lo[i] - os[i]) / ds[i], c = (hi[i] - os[i]) / ds[i];
        if (a > c) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        hit = t0 <= t1;
      }
      if (hit && t0 > 0.0) best = std::min(best, t0);
    }
    return best;
  }
};

constexpr int kW = 176, kH = 144;

/** The SwissRanger (176 x 144, 47.5 x 39.6 deg) 0.27 m up, 0.24 m ahead, pitched 0.17 rad down. */
std::vector<Point3> capture(const Scene& scene, double noise) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const double fx = 0.5 * kW / std::tan(0.5 * 0.829), fy = 0.5 * kH / std::tan(0.5 * 0.691), pitch = 0.17;
  const Point3 o{0.24, 0.0, 0.27};
  std::vector<Point3> pts;
  for (int r = 0; r < kH; ++r)
    for (int c = 0; c < kW; ++c) {
      const double u = (c + 0.5 - 0.5 * kW) / fx, v = (r + 0.5 - 0.5 * kH) / fy;
      // Sensor frame (x forward, y left, z up), pitched down about y.
      const double sx = 1.0, sy = -u, sz = -v, len = std::sqrt(sx * sx + sy * sy + sz * sz);
      const Point3 d{(std::cos(pitch) * sx + std::sin(pitch) * sz) / len, sy / len,
                     (-std::sin(pitch) * sx + std::cos(pitch) * sz) / len};
      double t = scene.cast(o, d);
      if (!std::isfinite(t) || t > 7.5 || t < 0.3) {
        pts.push_back(Point3{NAN, NAN, NAN});
        continue;
      }
      t += noise * (1.0 + t) * n(rng);
      pts.push_back(Point3{o.x + t * d.x, o.y + t * d.y, o.z + t * d.z});
    }
  return pts;
}

// A lying victim's torso (0.5 x 0.3 x 0.25 m) 1 m ahead.
const Box kTorso{1.0, -0.25, 0.0, 1.3, 0.25, 0.25};

TEST(SteepObstacles, ALyingVictimBelowTheFrontLaserIsAnObstacleAndTheFloorIsNot) {
  Scene scene;
  scene.boxes.push_back(kTorso);
    const auto obstacles = steepObstacles(capture(scene, 0.005), kW, kH, SteepObstacleParams());
  EXPECT_GT(obstacles.size(), 100u);
  for (const Point3& p : obstacles) ASSERT_TRUE(kTorso.near(p, 0.05)) << p.x << " " << p.y << " " << p.z;
}

TEST(SteepObstacles, ARampAndAClimbableStepAreNotObstaclesAWallIs) {
    Scene ramp;
  ramp.ramp_x = 0.8;
  EXPECT_TRUE(steepObstacles(capture(ramp, 0.005), kW, kH, SteepObstacleParams()).empty())
      << "a 15 deg ramp rises less than it runs";
  Scene step;
  step.boxes.push_back(Box{0.9, -3.0, 0.0, 5.0, 3.0, 0.15});
  EXPECT_TRUE(steepObstacles(capture(step, 0.005), kW, kH, SteepObstacleParams()).empty())
      << "a 15 cm step is below min_height";
  Scene wall;
  const Box kWall{1.5, -3.0, 0.0, 1.7, 3.0, 2.0};
  wall.boxes.push_back(kWall);
  const auto obstacles = steepObstacles(capture(wall, 0.005), kW, kH, SteepObstacleParams());
  EXPECT_GT(obstacles.size(), 1000u);
  for (const Point3& p : obstacles) {
    ASSERT_TRUE(kWall.near(p, 0.05));
    ASSERT_LE(p.z, 0.5) << "above the body's height does not count";
  }
}

TEST(SteepObstacles, NoisyDepthOnARampDoesNotReadAsAWall) {
  Scene ramp;
  ramp.ramp_x = 0.8;
    // Twice the SwissRanger's noise (sigma 1 cm + 1 % of the range).
  EXPECT_TRUE(steepObstacles(capture(ramp, 0.01), kW, kH, SteepObstacleParams()).empty());
}

TEST(SteepObstacles, RefusesACloudOfTheWrongSizeAndBadParameters) {
  EXPECT_THROW(steepObstacles(std::vector<Point3>(10), 4, 2, SteepObstacleParams()), std::invalid_argument);
  SteepObstacleParams p;
  p.min_height = 0.6;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SteepObstacleParams();
  p.min_rise = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace rugbot_perception
