// SPDX-License-Identifier: BSD-3-Clause
// Every sensor against analytic answers in worlds with one feature at a known place.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rugbot_driver/sim/bullet_ray_caster.h"
#include "rugbot_driver/sim/ray_caster.h"
#include "rugbot_driver/sim/world_loader.h"
#include "sim_test_worlds.h"

namespace rugbot_driver {
namespace sim {
namespace {

using testing::box;

World wallWorld() {
  std::vector<std::string> warnings;
  return loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/test/wall.world", &warnings);
}

SensorMounts mounts() { return mountsFromUrdfFile(RUGBOT_URDF); }

TEST(RayCaster, BoxAtKnownDistanceWithinAMillimetre) {
  World w = testing::flatWorld();
  w.bodies.push_back(box("b", Eigen::Vector3d(3.0, 0.5, 0.5), Eigen::Vector3d(1.0, 1.0, 1.0)));
  const RayCaster caster(w);
  Ray r;
  r.origin = Eigen::Vector3f(0, 0.5, 0.5);
  const RayHit h = caster.cast(r);
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.distance, 2.5, 1e-3);
  EXPECT_EQ(h.body, 1);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-5);
}

TEST(RayCaster, RotatedBoxWithinAMillimetre) {
  World w;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.bodies.push_back(box("b", Eigen::Vector3d(3.0, 0.0, 0.0), Eigen::Vector3d(0.4, 2.0, 1.0), r));
  const RayCaster caster(w);
  const Eigen::Vector3d n = r * Eigen::Vector3d::UnitX();  // the near face's normal is -n
  const Eigen::Vector3d face = Eigen::Vector3d(3.0, 0, 0) - 0.2 * n;
  for (double a = -0.2; a <= 0.2; a += 0.05) {
    Ray ray;
    ray.direction = Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f);
    const double exact = face.dot(n) / ray.direction.cast<double>().dot(n);
    EXPECT_NEAR(caster.cast(ray).distance, exact, 1e-3) << a;
  }
}

TEST(RayCaster, CurvedShapesWithinAMillimetre) {
  World w = testing::flatWorld();
  Body cyl;
  cyl.shape.type = Shape::Type::Cylinder;
  cyl.shape.radius = 0.5;
  cyl.shape.length = 1.0;
  cyl.pose.translation() = Eigen::Vector3d(3, 0, 0.5);
  w.bodies.push_back(cyl);
  Body sph;
  sph.shape.type = Shape::Type::Sphere;
  sph.shape.radius = 0.4;
  sph.pose.translation() = Eigen::Vector3d(0, 3, 0.5);
  w.bodies.push_back(sph);
  const RayCaster caster(w);
  for (int i = -20; i <= 20; ++i) {
    // Rays at many bearings towards the centres: the exact distance is centre distance - r.
    const double a = i * 0.006;  // all within both shapes' silhouettes
    Ray r;
    r.origin = Eigen::Vector3f(0, 0, 0.5);
    r.direction = Eigen::Vector3f(std::cos(a), std::sin(a), 0);
    const Eigen::Vector2d c(3, 0), o(0, 0), d(std::cos(a), std::sin(a));
    const double tc = (c - o).dot(d), perp = ((c - o) - tc * d).norm();
    const double exact = tc - std::sqrt(0.25 - perp * perp);
    EXPECT_NEAR(caster.cast(r).distance, exact, 1e-3) << a;
    r.direction = Eigen::Vector3f(std::sin(a), std::cos(a), 0);
    EXPECT_NEAR(caster.cast(r).distance, 3.0 * std::cos(a) - std::sqrt(0.16 - 9 * std::sin(a) * std::sin(a)), 1e-3);
  }
}

TEST(RayCaster, AgreesWithBulletRayTestInAnArena) {
  std::vector<std::string> warnings;
  const World w = loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/yellow_arena.world", &warnings);
  const RayCaster fast(w);
  const BulletRayCaster plain(w);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  auto inside = [&](const Eigen::Vector3f& p) {  // Bullet does not see a box from within
    for (const Body& b : w.bodies) {
      if (b.shape.type != Shape::Type::Box) continue;
      const Eigen::Vector3d local = b.pose.inverse() * p.cast<double>();
      if ((local.cwiseAbs() - 0.5 * b.shape.size).maxCoeff() < 0.05) return true;
    }
    return false;
  };
  std::vector<Ray> rays;
  while (rays.size() < 2000) {
    Ray r;
    r.origin = Eigen::Vector3f(3.5f * u(rng), 2.5f * u(rng), 0.3f + 0.2f * u(rng));
    r.direction = Eigen::Vector3f(u(rng), u(rng), 0.3f * u(rng)).normalized();
    r.max_range = 10.0f;
    if (!inside(r.origin)) rays.push_back(r);
  }
  std::vector<RayHit> a(rays.size()), b(rays.size());
  fast.cast(rays.data(), a.data(), rays.size());
  plain.cast(rays.data(), b.data(), rays.size());
  int agree = 0;
  for (size_t i = 0; i < rays.size(); ++i)
    if (a[i].hit() == b[i].hit() && (!a[i].hit() || std::abs(a[i].distance - b[i].distance) < 2e-3)) ++agree;
  // Bullet's box margins and the spheres' facets differ by under a millimetre; grazing rays
  // along an edge may split.
  EXPECT_GE(agree, 0.995 * rays.size());
}

TEST(LaserSensor, FrontLaserReadsTheWallWithoutNoise) {
  const World w = wallWorld();
  const RayCaster caster(w);
  LaserParams p;
  p.noise_floor = p.noise_fraction = 0.0;
  LaserSensor laser(p, 1);
  std::vector<float> ranges;
  const Eigen::Isometry3d pose = mounts().laser_front;  // the robot at the origin
  laser.scan(caster, pose, &ranges);
  ASSERT_EQ(ranges.size(), 682u);
  int checked = 0;
  for (int i = 0; i < 682; ++i) {
    const double a = p.angle_min + i * p.increment();
    if (std::abs(a) > 0.6) continue;  // the wall spans +-2 m at 2 m: well inside +-45 deg
    EXPECT_NEAR(ranges[i], 2.0 / std::cos(a), 1e-3) << "beam " << i;
    ++checked;
  }
  EXPECT_GT(checked, 150);
  // Behind the robot nothing is within 5.6 m: REP 117 +Inf.
  EXPECT_TRUE(std::isinf(ranges[0]) && ranges[0] > 0);
}

TEST(LaserSensor, TooCloseIsMinusInfinity) {
  World w = testing::flatWorld();
  w.bodies.push_back(box("b", Eigen::Vector3d(0.01, 0, 0.4), Eigen::Vector3d(0.01, 1, 1)));
  const RayCaster caster(w);
  LaserSensor laser(LaserParams(), 1);
  std::vector<float> ranges;
  laser.scan(caster, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.4)), &ranges);
  EXPECT_TRUE(std::isinf(ranges[341]) && ranges[341] < 0);
}

TEST(LaserSensor, InclinedLaserCentreBeamHitsTheGroundAhead) {
  const World w = testing::flatWorld();
  const RayCaster caster(w);
  LaserParams p;
  p.noise_floor = p.noise_fraction = 0.0;
  LaserSensor laser(p, 1);
  std::vector<float> ranges;
  const Eigen::Isometry3d pose = mounts().laser_down;
  laser.scan(caster, pose, &ranges);
  // The mount is 0.40 m high, pitched 77 deg down: the centre beams meet the floor 0.41 m away.
  const double expected = 0.40 / std::sin(1.343903524);
  EXPECT_NEAR(ranges[340], expected, 2e-3);
  EXPECT_NEAR(ranges[341], expected, 2e-3);
  const Eigen::Vector3d hit = pose * (ranges[341] * Eigen::Vector3d(std::cos(p.angle_min + 341 * p.increment()),
                                                                    std::sin(p.angle_min + 341 * p.increment()), 0));
  EXPECT_NEAR(hit.z(), 0.0, 1e-3);
  EXPECT_GT(hit.x(), 0.25) << "in front of the robot";
}

TEST(LaserSensor, NoiseIsSeededAndScales) {
  const World w = wallWorld();
  const RayCaster caster(w);
  LaserSensor a(LaserParams(), 5), b(LaserParams(), 5), c(LaserParams(), 6);
  std::vector<float> ra, rb, rc;
  const Eigen::Isometry3d pose = mounts().laser_front;
  a.scan(caster, pose, &ra);
  b.scan(caster, pose, &rb);
  c.scan(caster, pose, &rc);
  EXPECT_EQ(ra, rb);
  EXPECT_NE(ra, rc);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = 300; i < 382; ++i) {
    const double a_i = LaserParams().angle_min + i * LaserParams().increment();
    const double e = ra[i] - 2.0 / std::cos(a_i);
    sum += e;
    sum2 += e * e;
    ++n;
  }
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sigma, 0.02, 0.008) << "1 percent of 2 m";
}

TEST(DepthCamera, SwissRangerSeesTheWallWithRangeNoise) {
  const World w = wallWorld();
  const RayCaster caster(w);
  DepthCameraParams p;
  p.flying_pixel_probability = 0.0;
  DepthCamera cam(p, 3);
  DepthFrame f;
  const Eigen::Isometry3d pose = mounts().swissranger;
  cam.capture(caster, pose, &f);
  ASSERT_EQ(f.width, 176);
  ASSERT_EQ(f.height, 144);
  int on_wall = 0;
  double worst = 0;
  for (const auto& pt : f.points) {
    if (std::isnan(pt.x())) continue;
    const Eigen::Vector3d world = pose * pt.cast<double>();
    if (world.z() < 0.05) continue;  // the floor
    ++on_wall;
    worst = std::max(worst, std::abs(world.x() - 2.20));
  }
  EXPECT_GT(on_wall, 176 * 144 / 3);
  EXPECT_LT(worst, 0.08) << "sigma is 5 mm + 0.5 percent: 4 sigma at 2 m";
}

TEST(DepthCamera, TimeOfFlightMakesFlyingPixelsAtDepthEdges) {
  World w = testing::flatWorld();
  w.bodies.push_back(box("near", Eigen::Vector3d(1.5, 0.5, 0.5), Eigen::Vector3d(0.1, 1.0, 1.0)));
  w.bodies.push_back(box("far", Eigen::Vector3d(4.0, 0, 1.0), Eigen::Vector3d(0.1, 6.0, 2.0)));
  const RayCaster caster(w);
  DepthCameraParams p;
  p.noise_floor = p.noise_fraction = 0.0;
  DepthCamera cam(p, 3);
  DepthFrame f;
  const Eigen::Isometry3d pose(Eigen::Translation3d(0, 0, 0.5));
  cam.capture(caster, pose, &f);
  int between = 0;
  for (const auto& pt : f.points)
    if (!std::isnan(pt.x()) && pt.x() > 1.5 && pt.x() < 3.8) ++between;
  EXPECT_GT(between, 20) << "mixed pixels float between the near and the far face";
}

TEST(DepthCamera, StereoNoiseGrowsWithTheSquareOfRange) {
  auto sigmaAt = [](double distance) {
    World w = testing::flatWorld();
    w.bodies.push_back(box("wall", Eigen::Vector3d(distance + 0.05, 0, 1.0), Eigen::Vector3d(0.1, 20, 2)));
    const RayCaster caster(w);
    DepthCameraParams p = stereoDefaults();
    p.speckle_probability = 0.0;
    DepthCamera cam(p, 11);
    DepthFrame f;
    cam.capture(caster, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)), &f);
    double s = 0, s2 = 0;
    int n = 0;
    for (const auto& pt : f.points) {
      if (std::isnan(pt.x()) || pt.z() < -0.95) continue;  // the floor
      s += pt.x() - distance;
      s2 += (pt.x() - distance) * (pt.x() - distance);
      ++n;
    }
    return std::sqrt(s2 / n - (s / n) * (s / n));
  };
  const double near = sigmaAt(1.5), far = sigmaAt(3.0);
  EXPECT_NEAR(far / near, 4.0, 0.4);
}

TEST(ImageCamera, ThermalSeesVictimWarmAndAmbientElsewhere) {
  const World w = wallWorld();
  const RayCaster caster(w);
  ImageCameraParams p = thermalDefaults();
  p.noise = 0.0;
  ImageCamera cam(p, 1);
  ImageFrame f;
  // Look from the start at the victim 1.5 m to the left.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1.2, 0.0, 0.3);
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cam.capture(caster, w, pose, &f);
  ASSERT_EQ(f.celsius.size(), 160u * 120u);
  int warm = 0, ambient = 0;
  for (float t : f.celsius) {
    if (std::abs(t - 35.0f) < 1e-3f) ++warm;
    if (std::abs(t - 20.0f) < 1e-3f) ++ambient;
  }
  EXPECT_GT(warm, 200);
  EXPECT_GT(ambient, 1000);
  EXPECT_EQ(warm + ambient, static_cast<int>(f.celsius.size()));
}

TEST(ImageCamera, WebcamShadesSurfacesAndSeesMovingVictims) {
  World w = wallWorld();
  RayCaster caster(w);
  ImageCameraParams p;
  p.noise = 0.0;
  ImageCamera cam(p, 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(1.2, 0.3, 0.3);
  pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ImageFrame a, b;
  cam.capture(caster, w, pose, &a);
  caster.setVictimOffset(0, Eigen::Vector3f(0, 0, 0.05));
  caster.commit();
  cam.capture(caster, w, pose, &b);
  ASSERT_EQ(a.rgb.size(), 160u * 120u * 3u);
  int changed = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) changed += a.rgb[i] != b.rgb[i];
  EXPECT_GT(changed, 100) << "the victim's movement shows in the image";
  EXPECT_LT(changed, 160 * 120 / 2);
}

TEST(Co2Sensor, RisesNearAVictim) {
  const World w = wallWorld();
  Co2Params p;
  p.noise = 0.0;
  Co2Sensor s(p, 1);
  const double far = s.measure(w, Eigen::Vector3d(-4, -4, 0.3));
  const double near = s.measure(w, Eigen::Vector3d(1.0, 1.2, 0.3));
  EXPECT_NEAR(far, 400.0, 1.0);
  EXPECT_GT(near, 1000.0);
}

TEST(SensorMounts, ComeFromTheUrdf) {
  const SensorMounts m = mounts();
  EXPECT_NEAR(m.laser_front.translation().z(), 0.40, 1e-9);
  EXPECT_NEAR(m.laser_down.translation().x(), 0.24, 1e-9);
  const Eigen::Vector3d beam = m.laser_down.rotation() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::asin(-beam.z()), 77 * M_PI / 180, 1e-6);
  EXPECT_THROW(mountsFromUrdf("<robot name=\"r\"><link name=\"base_link\"/></robot>"), std::runtime_error);
  EXPECT_THROW(mountsFromUrdf("not xml"), std::runtime_error);
  EXPECT_THROW(mountsFromUrdfFile("/nonexistent/robot.urdf"), std::runtime_error);
}

}  // namespace
}  // namespace sim
}  // namespace rugbot_driver
