// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  ///< unit length
  float max_range = std::numeric_limits<float>::infinity();
};

struct RayHit {
  float distance = std::numeric_limits<float>::infinity();  ///< infinity: no return
  int body = -1;                                            ///< index into World::bodies
  int robot = -1;                                           ///< or the robot it hit
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();         ///< unit, facing the ray
  bool hit() const { return body >= 0 || robot >= 0; }
};

/** @brief What a camera sees where a ray hit: the body's surface, or a robot's. Needs hit.hit(). */
const Surface& surfaceOf(const World& world, const RayHit& hit);

/**
 * Casts sensor rays against a world's static geometry and its moving victims. Every shape is
 * turned into triangles (boxes exactly; cylinders and spheres with facets whose error is under
 * 1 mm for radii up to 1 m) and traced with Embree, which is many times faster per ray than
 * btCollisionWorld::rayTest (bench/sim_bench). Physics stays in Bullet; only sensors use this.
 * Robots are boxes of the given size (base_link at the centre of their bottom face) that move
 * with setRobotPose; a robot's own sensors do not see its own box (lookFrom).
 * Not thread-safe for setVictimOffset/setRobotPose/lookFrom/commit; cast() may run on several
 * threads at once.
 */
class RayCaster {
 public:
  explicit RayCaster(const World& world, size_t robots = 0, const Eigen::Vector3d& robot_size = Eigen::Vector3d(0.7, 0.5, 0.4));
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /** @brief Displaces victim `victim` (index into World::victims) from its place in the file. */
  void setVictimOffset(int victim, const Eigen::Vector3f& offset);
  /** @brief Places robot `robot` (base_link in the world). */
  void setRobotPose(size_t robot, const Eigen::Isometry3d& pose);
  /** @brief Casts from now on from robot `robot`'s sensors, which do not see it; -1: every robot seen. */
  void lookFrom(int robot);
  /** @brief Applies the offsets and poses set since the last commit. */
  void commit();

  void cast(const Ray* rays, RayHit* hits, size_t count) const;
  RayHit cast(const Ray& ray) const;

  size_t triangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/** @brief Appends the triangles of `shape` placed at `pose`; used by the ray caster and tests. */
void triangulate(const Shape& shape, const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3f>* vertices,
                 std::vector<Eigen::Vector3i>* triangles);

}  // namespace sim
}  // namespace rugbot_driver
