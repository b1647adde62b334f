// SPDX-License-Identifier: BSD-3-Clause
// Simulator speed (issue targets on 2 cores): real-time factor with lasers only (>= 50x) and
// with every sensor (>= 10x) in each arena, and the ray caster's cost per ray against a plain
// btCollisionWorld::rayTest loop on the same rays (>= 5x faster), all in one run.
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "rugbot_driver/sim/bullet_ray_caster.h"
#include "rugbot_driver/sim/ray_caster.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world_loader.h"

using namespace rugbot_driver;
using namespace rugbot_driver::sim;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/** Real-time factor of `sim_seconds` of a slow circling drive. */
double realTimeFactor(const World& world, bool cameras, double sim_seconds) {
  SimulatorParams p;
  p.mounts = mountsFromUrdfFile(RUGBOT_URDF);
  p.cameras = cameras;
  Simulator sim(world, p);
  const int steps = static_cast<int>(sim_seconds * p.physics_rate);
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    if (i % 20 == 0) sim.command(TrackSpeeds{0.35, 0.45, 0.0});
    sim.step();
  }
  return sim_seconds / seconds(t0, Clock::now());
}

/** SwissRanger-like fans of rays from random free places, as the sensors cast them. */
std::vector<Ray> sensorRays(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::vector<Ray> rays;
  rays.reserve(count);
  while (rays.size() < count) {
    const Eigen::Vector3f origin(3.5f * u(rng), 2.5f * u(rng), 0.3f);
    const float yaw = 3.14159f * u(rng);
    for (int r = 0; r < 144 && rays.size() < count; ++r)
      for (int c = 0; c < 176 && rays.size() < count; ++c) {
        Ray ray;
        ray.origin = origin;
        const float a = yaw + 0.41f * (c / 88.f - 1.f), e = -0.35f * (r / 72.f - 1.f);
        ray.direction = Eigen::Vector3f(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e));
        ray.max_range = 7.5f;
        rays.push_back(ray);
      }
  }
  return rays;
}

World boxWorld(int boxes) {
  World w;
  Body ground;
  ground.shape.type = Shape::Type::Plane;
  w.bodies.push_back(ground);
  std::mt19937 rng(400);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < boxes; ++i) {
    Body b;
    b.shape.size = Eigen::Vector3d(0.2 + 0.3 * std::abs(u(rng)), 0.2 + 0.3 * std::abs(u(rng)), 0.3 + 0.7 * std::abs(u(rng)));
    b.pose = Eigen::Translation3d(10 * u(rng), 10 * u(rng), b.shape.size.z() / 2) *
             Eigen::AngleAxisd(3.14 * u(rng), Eigen::Vector3d::UnitZ());
    w.bodies.push_back(b);
  }
  return w;
}

void rayBench(const std::string& name, const World& w) {
  const std::vector<Ray> rays = sensorRays(176 * 144 * 4, 3);
  std::vector<RayHit> hits(rays.size());
  const RayCaster fast(w);
  const BulletRayCaster plain(w);
  fast.cast(rays.data(), hits.data(), rays.size());  // warm up
  auto t0 = Clock::now();
  for (int k = 0; k < 5; ++k) fast.cast(rays.data(), hits.data(), rays.size());
  const double fast_us = 1e6 * seconds(t0, Clock::now()) / (5.0 * rays.size());
  t0 = Clock::now();
  plain.cast(rays.data(), hits.data(), rays.size());
  const double plain_us = 1e6 * seconds(t0, Clock::now()) / rays.size();
  std::printf("  %-22s %4zu bodies  RayCaster %.3f us/ray  btCollisionWorld::rayTest %.3f us/ray  ratio %.1fx (target >= 5x)\n",
              name.c_str(), w.bodies.size(), fast_us, plain_us, plain_us / fast_us);
  std::printf("  %-22s             one SwissRanger frame: %.1f ms vs %.1f ms\n", "", fast_us * 176 * 144 / 1000,
              plain_us * 176 * 144 / 1000);
}

}  // namespace

int main(int argc, char** argv) {
  const double sim_seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  std::printf("sim_bench: %g s of sim time per run, one thread\n", sim_seconds);
  std::printf("real-time factor (sim seconds per wall second):\n");
  for (const char* arena : {"yellow_arena", "orange_arena", "red_arena"}) {
    std::vector<std::string> warnings;
    const World w = loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/" + arena + ".world", &warnings);
    const double lasers = realTimeFactor(w, false, sim_seconds);
    const double all = realTimeFactor(w, true, sim_seconds);
    std::printf("  %-14s lasers only %6.1fx (target 50x: ratio %.2f)   every sensor %6.1fx (target 10x: ratio %.2f)\n",
                arena, lasers, lasers / 50.0, all, all / 10.0);
  }
  std::printf("ray casting, the same SwissRanger-shaped rays through both:\n");
  for (const char* arena : {"yellow_arena", "orange_arena", "red_arena"}) {
    std::vector<std::string> warnings;
    rayBench(arena, loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/" + arena + ".world", &warnings));
  }
  rayBench("400 random boxes", boxWorld(400));
  return 0;
}
