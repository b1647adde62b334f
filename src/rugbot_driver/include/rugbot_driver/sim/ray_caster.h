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
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();         ///< unit, facing the ray
  bool hit() const { return body >= 0; }
};

/**
 * Casts sensor rays against a world's static geometry and its moving victims. Every shape is
 * turned into triangles (boxes exactly; cylinders and spheres with facets whose error is under
 * 1 mm for radii up to 1 m) and traced with Embree, which is many times faster per ray than
 * btCollisionWorld::rayTest (bench/sim_bench). Physics stays in Bullet; only sensors use this.
 * Not thread-safe for setVictimOffset/commit; cast() may run on several threads at once.
 */
class RayCaster {
 public:
  explicit RayCaster(const World& world);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /** @brief Displaces victim `victim` (index into World::victims) from its place in the file. */
  void setVictimOffset(int victim, const Eigen::Vector3f& offset);
  /** @brief Applies the offsets set since the last commit. */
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
