// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <memory>

#include "rugbot_driver/sim/ray_caster.h"
#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

/**
 * The plain way to cast sensor rays: one btCollisionWorld::rayTest per ray against the world's
 * Bullet shapes. Kept as the baseline RayCaster is measured against (bench/sim_bench) and as an
 * independent check of its geometry in tests; still victims only.
 */
class BulletRayCaster {
 public:
  explicit BulletRayCaster(const World& world);
  ~BulletRayCaster();
  void cast(const Ray* rays, RayHit* hits, size_t count) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace rugbot_driver
