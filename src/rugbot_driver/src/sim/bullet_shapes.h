// SPDX-License-Identifier: BSD-3-Clause
// Private to the simulator core: the world's static bodies as Bullet collision objects.
#pragma once

#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

/** Owns one btCollisionObject per World body; an object's user index is its body index. */
class StaticBodies {
 public:
  explicit StaticBodies(const World& world);
  const Body* bodyOf(const btCollisionObject* object) const;

  std::vector<std::unique_ptr<btCollisionObject>> objects;

 private:
  const World& world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
};

}  // namespace sim
}  // namespace rugbot_driver
