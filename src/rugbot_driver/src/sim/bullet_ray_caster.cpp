// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/bullet_ray_caster.h"

#include <cmath>

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include "bullet_shapes.h"

namespace rugbot_driver {
namespace sim {

struct BulletRayCaster::Impl {
  explicit Impl(const World& w) : statics(w), world(&dispatcher, &broadphase, &config) {
    for (auto& o : statics.objects) world.addCollisionObject(o.get());
    world.updateAabbs();
  }
  ~Impl() {
    for (auto& o : statics.objects) world.removeCollisionObject(o.get());
  }
  StaticBodies statics;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world;
};

BulletRayCaster::BulletRayCaster(const World& world) : impl_(std::make_unique<Impl>(world)) {}
BulletRayCaster::~BulletRayCaster() = default;

void BulletRayCaster::cast(const Ray* rays, RayHit* hits, size_t count) const {
  for (size_t i = 0; i < count; ++i) {
    const Ray& r = rays[i];
    const float range = std::isfinite(r.max_range) ? r.max_range : 1000.0f;
    const btVector3 from(r.origin.x(), r.origin.y(), r.origin.z());
    const btVector3 to = from + range * btVector3(r.direction.x(), r.direction.y(), r.direction.z());
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    // Bullet's default sub-simplex cast is centimetres off on convex shapes; GJK is the exact one.
    cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    impl_->world.rayTest(from, to, cb);
    RayHit& h = hits[i];
    h = RayHit();
    if (!cb.hasHit()) continue;
    h.distance = cb.m_closestHitFraction * range;
    h.body = cb.m_collisionObject->getUserIndex();
    Eigen::Vector3f n(cb.m_hitNormalWorld.x(), cb.m_hitNormalWorld.y(), cb.m_hitNormalWorld.z());
    h.normal = n.normalized();
  }
}

}  // namespace sim
}  // namespace rugbot_driver
