// SPDX-License-Identifier: BSD-3-Clause
#include "bullet_shapes.h"

namespace rugbot_driver {
namespace sim {

StaticBodies::StaticBodies(const World& world) : world_(world) {
  for (size_t i = 0; i < world.bodies.size(); ++i) {
    const Body& body = world.bodies[i];
    const Shape& s = body.shape;
    std::unique_ptr<btCollisionShape> shape;
    btTransform pose;
    const Eigen::Matrix<btScalar, 4, 4> m = body.pose.matrix().cast<btScalar>();
    pose.setFromOpenGLMatrix(m.data());
    switch (s.type) {
      case Shape::Type::Box:
        shape = std::make_unique<btBoxShape>(btVector3(s.size.x() / 2, s.size.y() / 2, s.size.z() / 2));
        break;
      case Shape::Type::Cylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2));
        break;
      case Shape::Type::Sphere:
        shape = std::make_unique<btSphereShape>(s.radius);
        break;
      case Shape::Type::Plane:
        shape = std::make_unique<btStaticPlaneShape>(btVector3(s.normal.x(), s.normal.y(), s.normal.z()), 0.0);
        break;
      case Shape::Type::Mesh: {
        auto mesh = std::make_unique<btTriangleMesh>();
        for (const auto& t : s.triangles) {
          const auto& a = s.vertices[t[0]];
          const auto& b = s.vertices[t[1]];
          const auto& c = s.vertices[t[2]];
          mesh->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                            btVector3(c.x(), c.y(), c.z()));
        }
        shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
        meshes_.push_back(std::move(mesh));
        break;
      }
    }
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(pose);
    object->setFriction(body.surface.friction);
    object->setRestitution(0.0);
    object->setUserIndex(static_cast<int>(i));
    objects.push_back(std::move(object));
    shapes_.push_back(std::move(shape));
  }
}

const Body* StaticBodies::bodyOf(const btCollisionObject* object) const {
  const int i = object ? object->getUserIndex() : -1;
  return (i >= 0 && i < static_cast<int>(world_.bodies.size())) ? &world_.bodies[i] : nullptr;
}

}  // namespace sim
}  // namespace rugbot_driver
