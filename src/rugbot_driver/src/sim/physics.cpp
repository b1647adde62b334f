// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/physics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

#include "bullet_shapes.h"

namespace rugbot_driver {
namespace sim {

void RobotParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string(name) + " must be > 0");
  };
  positive(mass, "mass");
  positive(com_height, "com_height");
  positive(chassis_length, "chassis_length");
  positive(chassis_width, "chassis_width");
  positive(chassis_height, "chassis_height");
  positive(track_length, "track_length");
  positive(track_width, "track_width");
  positive(wheel_radius, "wheel_radius");
  positive(track_separation, "track_separation");
  positive(flipper_length, "flipper_length");
  positive(flipper_radius, "flipper_radius");
  positive(flipper_speed, "flipper_speed");
  positive(max_track_speed, "max_track_speed");
  positive(max_track_accel, "max_track_accel");
  positive(track_friction, "track_friction");
  positive(motor_stall_force, "motor_stall_force");
  positive(motor_force_per_amp, "motor_force_per_amp");
  if (track_length < 2.0 * wheel_radius) throw std::invalid_argument("track_length must be >= 2 wheel_radius");
  if (!(min_flipper < max_flipper)) throw std::invalid_argument("min_flipper must be < max_flipper");
}

namespace {

enum class Part { Chassis, LeftTrack, RightTrack, LeftFlipper, RightFlipper };

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

}  // namespace

struct Physics::Impl {
  /** A discrete world that sets the belt friction of the robot's contacts before each solve. */
  class TrackedWorld : public btDiscreteDynamicsWorld {
   public:
    TrackedWorld(btDispatcher* d, btBroadphaseInterface* b, btConstraintSolver* s, btCollisionConfiguration* c,
                 Impl* owner)
        : btDiscreteDynamicsWorld(d, b, s, c), owner_(owner) {}

   protected:
    void solveConstraints(btContactSolverInfo& info) override {
      owner_->prepareContacts();
      btDiscreteDynamicsWorld::solveConstraints(info);
    }

   private:
    Impl* owner_;
  };

  const RobotParams& p;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<TrackedWorld> world;
  StaticBodies statics;
  std::vector<const Body*> body_of_object;  // user index of a static object -> its World body

  btCompoundShape robot_shape;
  std::vector<std::unique_ptr<btCollisionShape>> robot_children;
  std::vector<Part> part_of_child;
  int left_flipper_child = -1, right_flipper_child = -1;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> robot;
  btTransform com_to_base;  // base_link in the rigid body's (centre of mass) frame

  double belt_left = 0.0, belt_right = 0.0, target_left = 0.0, target_right = 0.0;
  double flipper = 0.0, target_flipper = 0.0;
  double normal_left = 0.0, normal_right = 0.0;  // [N] from the last step
  double filtered_force[2] = {0.0, 0.0};          // [N] low-passed tractive force
  double dt = 0.005;

  Impl(const World& w, const RobotParams& params) : p(params), statics(w) {
    world = std::make_unique<TrackedWorld>(&dispatcher, &broadphase, &solver, &config, this);
    world->setGravity(btVector3(0, 0, -9.81));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = 20;
    // Randomised constraint order (seeded inside Bullet, so still deterministic) keeps the
    // sequential solver from favouring the first contacts, which made turns pivot on one end.
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_RANDMIZE_ORDER;
    for (auto& object : statics.objects) world->addCollisionObject(object.get());
    buildRobot();
  }

  ~Impl() {
    if (robot) world->removeRigidBody(robot.get());
    for (auto& object : statics.objects) world->removeCollisionObject(object.get());
  }

  void addChild(std::unique_ptr<btCollisionShape> shape, const btTransform& in_base, Part part) {
    robot_shape.addChildShape(com_to_base * in_base, shape.get());
    robot_children.push_back(std::move(shape));
    part_of_child.push_back(part);
  }

  btTransform flipperTransform(double side) const {
    // Pivot on the front axle; positive angles raise the tips (rotation about -y).
    btTransform pivot(btQuaternion(btVector3(0, 1, 0), -flipper),
                      btVector3(p.flipper_pivot_x, side * p.flipper_separation / 2, p.wheel_radius));
    btTransform along(btQuaternion::getIdentity(), btVector3(p.flipper_length / 2, 0, 0));
    return pivot * along;
  }

  void buildRobot() {
    com_to_base.setIdentity();
    com_to_base.setOrigin(btVector3(0, 0, -p.com_height));
    const double inner = p.track_length - 2 * p.wheel_radius;  // between the wheel centres
    addChild(std::make_unique<btBoxShape>(btVector3(p.chassis_length / 2, p.chassis_width / 2, p.chassis_height / 2)),
             btTransform(btQuaternion::getIdentity(), btVector3(0, 0, p.chassis_clearance + p.chassis_height / 2)),
             Part::Chassis);
    for (double side : {1.0, -1.0}) {
      const Part part = side > 0 ? Part::LeftTrack : Part::RightTrack;
      const double y = side * p.track_separation / 2;
      if (inner > 0)
        addChild(std::make_unique<btBoxShape>(btVector3(inner / 2, p.track_width / 2, p.wheel_radius)),
                 btTransform(btQuaternion::getIdentity(), btVector3(0, y, p.wheel_radius)), part);
      for (double end : {1.0, -1.0})
        addChild(std::make_unique<btCylinderShape>(btVector3(p.wheel_radius, p.track_width / 2, p.wheel_radius)),
                 btTransform(btQuaternion::getIdentity(), btVector3(end * inner / 2, y, p.wheel_radius)), part);
    }
    left_flipper_child = static_cast<int>(robot_children.size());
    addChild(std::make_unique<btCapsuleShapeX>(p.flipper_radius, p.flipper_length), flipperTransform(1.0),
             Part::LeftFlipper);
    right_flipper_child = static_cast<int>(robot_children.size());
    addChild(std::make_unique<btCapsuleShapeX>(p.flipper_radius, p.flipper_length), flipperTransform(-1.0),
             Part::RightFlipper);

    // Inertia of a solid box of the base's outer size about the centre of mass.
    const double lx = p.track_length, ly = p.track_separation + p.track_width, lz = p.chassis_clearance + p.chassis_height;
    const btVector3 inertia(p.mass / 12 * (ly * ly + lz * lz), p.mass / 12 * (lx * lx + lz * lz),
                            p.mass / 12 * (lx * lx + ly * ly));
    motion = std::make_unique<btDefaultMotionState>();
    btRigidBody::btRigidBodyConstructionInfo ci(p.mass, motion.get(), &robot_shape, inertia);
    ci.m_friction = p.track_friction;
    ci.m_restitution = 0.0;
    robot = std::make_unique<btRigidBody>(ci);
    robot->setActivationState(DISABLE_DEACTIVATION);
    robot->setCcdMotionThreshold(0.05);
    robot->setCcdSweptSphereRadius(0.05);
    world->addRigidBody(robot.get());
  }

  void place(const Eigen::Isometry3d& base_pose) {
    btTransform base;
    base.setOrigin(bt(base_pose.translation()));
    const Eigen::Quaterniond q(base_pose.rotation());
    base.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    const btTransform com = base * com_to_base.inverse();
    robot->setWorldTransform(com);
    robot->setInterpolationWorldTransform(com);
    motion->setWorldTransform(com);
    robot->setLinearVelocity(btVector3(0, 0, 0));
    robot->setAngularVelocity(btVector3(0, 0, 0));
    robot->clearForces();
    belt_left = belt_right = target_left = target_right = 0.0;
    normal_left = normal_right = 0.5 * p.mass * 9.81;
  }

  Part partOf(const btManifoldPoint& pt, bool robot_is_a) const {
    const int child = robot_is_a ? pt.m_index0 : pt.m_index1;
    if (child < 0 || child >= static_cast<int>(part_of_child.size())) return Part::Chassis;
    return part_of_child[child];
  }

  /** Belt direction of a part in the world. */
  btVector3 beltDirection(Part part) const {
    const btMatrix3x3& r = robot->getWorldTransform().getBasis();
    if (part == Part::LeftFlipper || part == Part::RightFlipper)
      return r * btMatrix3x3(btQuaternion(btVector3(0, 1, 0), -flipper)) * btVector3(1, 0, 0);
    return r * btVector3(1, 0, 0);
  }

  void prepareContacts() {
    const int n = dispatcher.getNumManifolds();
    const double weight_share = 0.5 * p.mass * 9.81;
    for (int m = 0; m < n; ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const bool robot_is_a = manifold->getBody0() == robot.get();
      if (!robot_is_a && manifold->getBody1() != robot.get()) continue;
      const btCollisionObject* other = robot_is_a ? manifold->getBody1() : manifold->getBody0();
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        btManifoldPoint& pt = manifold->getContactPoint(c);
        const Part part = partOf(pt, robot_is_a);
        pt.m_combinedFriction = p.track_friction * other->getFriction();
        if (part == Part::Chassis) continue;
        const bool left = part == Part::LeftTrack || part == Part::LeftFlipper;
        const btVector3& normal = pt.m_normalWorldOnB;
        btVector3 dir = beltDirection(part);
        dir -= normal * normal.dot(dir);
        if (dir.length2() < 1e-6) continue;  // belt pressed straight into a face: no drive
        dir.normalize();
        pt.m_lateralFrictionDir1 = dir;
        pt.m_lateralFrictionDir2 = dir.cross(normal).normalized();
        const double belt = left ? belt_left : belt_right;
        pt.m_contactMotion1 = robot_is_a ? belt : -belt;
        pt.m_contactMotion2 = 0.0;
        pt.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
        // The motor cannot push harder than its stall force: cap the friction of its contacts.
        const double load = std::max(left ? normal_left : normal_right, 0.05 * weight_share);
        pt.m_combinedFriction = std::min<double>(pt.m_combinedFriction, p.motor_stall_force / load);
      }
    }
  }

  static double ramp(double from, double to, double max_step) {
    return from + std::clamp(to - from, -max_step, max_step);
  }
};

Physics::Physics(const World& world, const RobotParams& params, const Eigen::Isometry3d& start) : params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(world, params_);
  reset(start);
}

Physics::~Physics() = default;

void Physics::reset(const Eigen::Isometry3d& pose) {
  impl_->place(pose);
  step(0.0);
}

void Physics::command(double left, double right, double flipper) {
  impl_->target_left = left;
  impl_->target_right = right;
  impl_->target_flipper = std::clamp(flipper, params_.min_flipper, params_.max_flipper);
}

void Physics::step(double dt) {
  Impl& s = *impl_;
  if (dt > 0.0) {
    s.dt = dt;
    s.belt_left = Impl::ramp(s.belt_left, s.target_left, params_.max_track_accel * dt);
    s.belt_right = Impl::ramp(s.belt_right, s.target_right, params_.max_track_accel * dt);
    const double previous_flipper = s.flipper;
    s.flipper = Impl::ramp(s.flipper, s.target_flipper, params_.flipper_speed * dt);
    if (s.flipper != previous_flipper) {
      s.robot_shape.updateChildTransform(s.left_flipper_child, s.com_to_base * s.flipperTransform(1.0), false);
      s.robot_shape.updateChildTransform(s.right_flipper_child, s.com_to_base * s.flipperTransform(-1.0), true);
    }
    state_.flipper_current = s.flipper != previous_flipper ? 1.5 : 0.3;
    s.world->stepSimulation(dt, 1, dt);
  }

  // Read back what the solver did at the robot's contacts.
  double normal[2] = {0, 0}, force[2] = {0, 0};
  bool contact = false;
  state_.collisions.clear();
  const int n = s.dispatcher.getNumManifolds();
  for (int m = 0; m < n; ++m) {
    btPersistentManifold* manifold = s.dispatcher.getManifoldByIndexInternal(m);
    const bool robot_is_a = manifold->getBody0() == s.robot.get();
    if (!robot_is_a && manifold->getBody1() != s.robot.get()) continue;
    const btCollisionObject* other = robot_is_a ? manifold->getBody1() : manifold->getBody0();
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& pt = manifold->getContactPoint(c);
      if (pt.getDistance() > 0.01) continue;
      contact = true;
      const Part part = s.partOf(pt, robot_is_a);
      if (part == Part::Chassis || std::abs(pt.m_normalWorldOnB.z()) < 0.5) {
        const Body* b = s.statics.bodyOf(other);
        const std::string name = b ? b->name : "?";
        if (std::find(state_.collisions.begin(), state_.collisions.end(), name) == state_.collisions.end())
          state_.collisions.push_back(name);
      }
      if (part == Part::Chassis) continue;
      if (!(pt.m_contactPointFlags & BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED) || s.dt <= 0) continue;
      const int side = (part == Part::LeftTrack || part == Part::LeftFlipper) ? 0 : 1;
      normal[side] += pt.m_appliedImpulse / s.dt;
      force[side] += (robot_is_a ? 1.0 : -1.0) * pt.m_appliedImpulseLateral1 / s.dt;
    }
  }
  s.normal_left = normal[0];
  s.normal_right = normal[1];
  state_.in_contact = contact;

  const btTransform com = s.robot->getWorldTransform();
  const btTransform base = com * s.com_to_base;
  state_.pose.translation() = Eigen::Vector3d(base.getOrigin().x(), base.getOrigin().y(), base.getOrigin().z());
  const btQuaternion q = base.getRotation();
  state_.pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  const btVector3 w = s.robot->getAngularVelocity();
  const btVector3 v = s.robot->getVelocityInLocalPoint(base.getOrigin() - com.getOrigin());
  state_.angular_velocity = Eigen::Vector3d(w.x(), w.y(), w.z());
  state_.linear_velocity = Eigen::Vector3d(v.x(), v.y(), v.z());
  state_.flipper = s.flipper;

  // Encoders: the belt turns at its commanded speed unless the motor is at its force limit,
  // where it turns with the ground under it (a slipping belt still turns: odometry sees slip).
  const btVector3 forward = base.getBasis() * btVector3(1, 0, 0);
  const double yaw_rate = state_.angular_velocity.dot(Eigen::Vector3d(base.getBasis()[0][2], base.getBasis()[1][2],
                                                                      base.getBasis()[2][2]));
  const double ground_speed = v.dot(forward);
  TrackState* tracks[2] = {&state_.left, &state_.right};
  const double belts[2] = {s.belt_left, s.belt_right};
  const double targets[2] = {s.target_left, s.target_right};
  for (int side = 0; side < 2; ++side) {
    TrackState& t = *tracks[side];
    const double lateral = (side == 0 ? -0.5 : 0.5) * params_.track_separation;
    const double track_ground = ground_speed + lateral * yaw_rate;
    // The solver's per-step impulses jitter; a motor's current is smooth (its inductance and
    // the controller's filter), so the reported force is low-passed over ~50 ms.
    double& filtered = s.filtered_force[side];
    filtered += (force[side] - filtered) * std::min(1.0, s.dt / 0.05);
    const bool saturated = std::abs(filtered) > 0.85 * params_.motor_stall_force;
    t.target = targets[side];
    t.belt_speed = saturated ? track_ground : belts[side];
    t.force = filtered;
    t.current = params_.motor_idle_current + std::abs(filtered) / params_.motor_force_per_amp;
    t.stalled = saturated && std::abs(t.target) > 0.05 && std::abs(track_ground) < 0.25 * std::abs(t.target);
  }
}

}  // namespace sim
}  // namespace rugbot_driver
