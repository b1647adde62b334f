// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/physics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

/** One Rugbot: its compound body, its belts and flipper, and what the solver did at its contacts. */
struct RobotBody {
  const RobotParams& p;
  btCompoundShape shape;
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::vector<Part> part_of_child;
  int left_flipper_child = -1, right_flipper_child = -1;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  btTransform com_to_base;  // base_link in the rigid body's (centre of mass) frame
  std::string name;         // what another robot's collision list calls it

  double belt_left = 0.0, belt_right = 0.0, target_left = 0.0, target_right = 0.0;
  double flipper = 0.0, target_flipper = 0.0;
  double normal_left = 0.0, normal_right = 0.0;  // [N] from the last step
  double filtered_force[2] = {0.0, 0.0};          // [N] low-passed tractive force
  RobotState state;

  RobotBody(const RobotParams& params, std::string robot_name) : p(params), name(std::move(robot_name)) {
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
    left_flipper_child = static_cast<int>(children.size());
    addChild(std::make_unique<btCapsuleShapeX>(p.flipper_radius, p.flipper_length), flipperTransform(1.0),
             Part::LeftFlipper);
    right_flipper_child = static_cast<int>(children.size());
    addChild(std::make_unique<btCapsuleShapeX>(p.flipper_radius, p.flipper_length), flipperTransform(-1.0),
             Part::RightFlipper);

    // Inertia of a solid box of the base's outer size about the centre of mass.
    const double lx = p.track_length, ly = p.track_separation + p.track_width, lz = p.chassis_clearance + p.chassis_height;
    const btVector3 inertia(p.mass / 12 * (ly * ly + lz * lz), p.mass / 12 * (lx * lx + lz * lz),
                            p.mass / 12 * (lx * lx + ly * ly));
    motion = std::make_unique<btDefaultMotionState>();
    btRigidBody::btRigidBodyConstructionInfo ci(p.mass, motion.get(), &shape, inertia);
    ci.m_friction = p.track_friction;
    ci.m_restitution = 0.0;
    body = std::make_unique<btRigidBody>(ci);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setCcdMotionThreshold(0.05);
    body->setCcdSweptSphereRadius(0.05);
  }

  void addChild(std::unique_ptr<btCollisionShape> child, const btTransform& in_base, Part part) {
    shape.addChildShape(com_to_base * in_base, child.get());
    children.push_back(std::move(child));
    part_of_child.push_back(part);
  }

  btTransform flipperTransform(double side) const {
    // Pivot on the front axle; positive angles raise the tips (rotation about -y).
    btTransform pivot(btQuaternion(btVector3(0, 1, 0), -flipper),
                      btVector3(p.flipper_pivot_x, side * p.flipper_separation / 2, p.wheel_radius));
    btTransform along(btQuaternion::getIdentity(), btVector3(p.flipper_length / 2, 0, 0));
    return pivot * along;
  }

  void place(const Eigen::Isometry3d& base_pose) {
    btTransform base;
    base.setOrigin(bt(base_pose.translation()));
    const Eigen::Quaterniond q(base_pose.rotation());
    base.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    const btTransform com = base * com_to_base.inverse();
    body->setWorldTransform(com);
    body->setInterpolationWorldTransform(com);
    motion->setWorldTransform(com);
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->clearForces();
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
    const btMatrix3x3& r = body->getWorldTransform().getBasis();
    if (part == Part::LeftFlipper || part == Part::RightFlipper)
      return r * btMatrix3x3(btQuaternion(btVector3(0, 1, 0), -flipper)) * btVector3(1, 0, 0);
    return r * btVector3(1, 0, 0);
  }

  /** Belt friction for one of this robot's contacts with the static world. */
  void prepareContact(btManifoldPoint& pt, bool robot_is_a, const btCollisionObject* other) const {
    const double weight_share = 0.5 * p.mass * 9.81;
    const Part part = partOf(pt, robot_is_a);
    pt.m_combinedFriction = p.track_friction * other->getFriction();
    if (part == Part::Chassis) return;
    const bool left = part == Part::LeftTrack || part == Part::LeftFlipper;
    const btVector3& normal = pt.m_normalWorldOnB;
    btVector3 dir = beltDirection(part);
    dir -= normal * normal.dot(dir);
    if (dir.length2() < 1e-6) return;  // belt pressed straight into a face: no drive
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

  void advance(double dt) {
    belt_left = ramp(belt_left, target_left, p.max_track_accel * dt);
    belt_right = ramp(belt_right, target_right, p.max_track_accel * dt);
    const double previous_flipper = flipper;
    flipper = ramp(flipper, target_flipper, p.flipper_speed * dt);
    if (flipper != previous_flipper) {
      shape.updateChildTransform(left_flipper_child, com_to_base * flipperTransform(1.0), false);
      shape.updateChildTransform(right_flipper_child, com_to_base * flipperTransform(-1.0), true);
    }
    state.flipper_current = flipper != previous_flipper ? 1.5 : 0.3;
  }

  static double ramp(double from, double to, double max_step) {
    return from + std::clamp(to - from, -max_step, max_step);
  }
};

}  // namespace

struct Physics::Impl {
  /** A discrete world that sets the belt friction of the robots' contacts before each solve. */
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

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<TrackedWorld> world;
  StaticBodies statics;
  std::vector<std::unique_ptr<RobotBody>> robots;
  double dt = 0.005;

  Impl(const World& w, const RobotParams& params, size_t count) : statics(w) {
    world = std::make_unique<TrackedWorld>(&dispatcher, &broadphase, &solver, &config, this);
    world->setGravity(btVector3(0, 0, -9.81));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = 20;
    // Randomised constraint order (seeded inside Bullet, so still deterministic) keeps the
    // sequential solver from favouring the first contacts, which made turns pivot on one end.
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_RANDMIZE_ORDER;
    for (auto& object : statics.objects) world->addCollisionObject(object.get());
    for (size_t i = 0; i < count; ++i) {
      robots.push_back(std::make_unique<RobotBody>(params, "robot " + std::to_string(i + 1)));
      world->addRigidBody(robots.back()->body.get());
    }
  }

  ~Impl() {
    for (auto& r : robots) world->removeRigidBody(r->body.get());
    for (auto& object : statics.objects) world->removeCollisionObject(object.get());
  }

  /** The robot a collision object is, or null for the static world. */
  RobotBody* robotOf(const btCollisionObject* o) const {
    for (const auto& r : robots)
      if (r->body.get() == o) return r.get();
    return nullptr;
  }

  void prepareContacts() {
    const int n = dispatcher.getNumManifolds();
    for (int m = 0; m < n; ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      RobotBody* a = robotOf(manifold->getBody0());
      RobotBody* b = robotOf(manifold->getBody1());
      if (!a && !b) continue;
      // Robot against robot: plain friction, no belt drive (pushing another robot is a collision).
      if (a && b) continue;
      RobotBody* r = a ? a : b;
      const btCollisionObject* other = a ? manifold->getBody1() : manifold->getBody0();
      for (int c = 0; c < manifold->getNumContacts(); ++c) r->prepareContact(manifold->getContactPoint(c), a != nullptr, other);
    }
  }

  /** Reads back what the solver did at one robot's contacts, and its encoders. */
  void readBack(RobotBody& s) {
    const RobotParams& params = s.p;
    RobotState& state = s.state;
    double normal[2] = {0, 0}, force[2] = {0, 0};
    bool contact = false;
    state.collisions.clear();
    const int n = dispatcher.getNumManifolds();
    for (int m = 0; m < n; ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const bool robot_is_a = manifold->getBody0() == s.body.get();
      if (!robot_is_a && manifold->getBody1() != s.body.get()) continue;
      const btCollisionObject* other = robot_is_a ? manifold->getBody1() : manifold->getBody0();
      const RobotBody* other_robot = robotOf(other);
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        const btManifoldPoint& pt = manifold->getContactPoint(c);
        if (pt.getDistance() > 0.01) continue;
        contact = true;
        const Part part = s.partOf(pt, robot_is_a);
        if (other_robot || part == Part::Chassis || std::abs(pt.m_normalWorldOnB.z()) < 0.5) {
          const Body* b = statics.bodyOf(other);
          const std::string name = other_robot ? other_robot->name : b ? b->name : "?";
          if (std::find(state.collisions.begin(), state.collisions.end(), name) == state.collisions.end())
            state.collisions.push_back(name);
        }
        if (part == Part::Chassis || other_robot) continue;
        if (!(pt.m_contactPointFlags & BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED) || dt <= 0) continue;
        const int side = (part == Part::LeftTrack || part == Part::LeftFlipper) ? 0 : 1;
        normal[side] += pt.m_appliedImpulse / dt;
        force[side] += (robot_is_a ? 1.0 : -1.0) * pt.m_appliedImpulseLateral1 / dt;
      }
    }
    s.normal_left = normal[0];
    s.normal_right = normal[1];
    state.in_contact = contact;

    const btTransform com = s.body->getWorldTransform();
    const btTransform base = com * s.com_to_base;
    state.pose.translation() = Eigen::Vector3d(base.getOrigin().x(), base.getOrigin().y(), base.getOrigin().z());
    const btQuaternion q = base.getRotation();
    state.pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
    const btVector3 w = s.body->getAngularVelocity();
    const btVector3 v = s.body->getVelocityInLocalPoint(base.getOrigin() - com.getOrigin());
    state.angular_velocity = Eigen::Vector3d(w.x(), w.y(), w.z());
    state.linear_velocity = Eigen::Vector3d(v.x(), v.y(), v.z());
    state.flipper = s.flipper;

    // Encoders: the belt turns at its commanded speed unless the motor is at its force limit,
    // where it turns with the ground under it (a slipping belt still turns: odometry sees slip).
    const btVector3 forward = base.getBasis() * btVector3(1, 0, 0);
    const double yaw_rate = state.angular_velocity.dot(Eigen::Vector3d(base.getBasis()[0][2], base.getBasis()[1][2],
                                                                       base.getBasis()[2][2]));
    const double ground_speed = v.dot(forward);
    TrackState* tracks[2] = {&state.left, &state.right};
    const double belts[2] = {s.belt_left, s.belt_right};
    const double targets[2] = {s.target_left, s.target_right};
    for (int side = 0; side < 2; ++side) {
      TrackState& t = *tracks[side];
      const double lateral = (side == 0 ? -0.5 : 0.5) * params.track_separation;
      const double track_ground = ground_speed + lateral * yaw_rate;
      // The solver's per-step impulses jitter; a motor's current is smooth (its inductance and
      // the controller's filter), so the reported force is low-passed over ~50 ms.
      double& filtered = s.filtered_force[side];
      filtered += (force[side] - filtered) * std::min(1.0, dt / 0.05);
      const bool saturated = std::abs(filtered) > 0.85 * params.motor_stall_force;
      t.target = targets[side];
      t.belt_speed = saturated ? track_ground : belts[side];
      t.force = filtered;
      t.current = params.motor_idle_current + std::abs(filtered) / params.motor_force_per_amp;
      t.stalled = saturated && std::abs(t.target) > 0.05 && std::abs(track_ground) < 0.25 * std::abs(t.target);
    }
  }
};

Physics::Physics(const World& world, const RobotParams& params, const Eigen::Isometry3d& start)
    : Physics(world, params, std::vector<Eigen::Isometry3d>{start}) {}

Physics::Physics(const World& world, const RobotParams& params, const std::vector<Eigen::Isometry3d>& starts)
    : params_(params) {
  params_.validate();
  if (starts.empty()) throw std::invalid_argument("Physics needs at least one robot");
  impl_ = std::make_unique<Impl>(world, params_, starts.size());
  for (size_t i = 0; i < starts.size(); ++i) impl_->robots[i]->place(starts[i]);
  step(0.0);
}

Physics::~Physics() = default;

size_t Physics::robots() const { return impl_->robots.size(); }

void Physics::reset(size_t robot, const Eigen::Isometry3d& pose) {
  impl_->robots.at(robot)->place(pose);
  step(0.0);
}

void Physics::command(size_t robot, double left, double right, double flipper) {
  RobotBody& r = *impl_->robots.at(robot);
  r.target_left = left;
  r.target_right = right;
  r.target_flipper = std::clamp(flipper, params_.min_flipper, params_.max_flipper);
}

const RobotState& Physics::state(size_t robot) const { return impl_->robots.at(robot)->state; }

void Physics::step(double dt) {
  Impl& s = *impl_;
  if (dt > 0.0) {
    s.dt = dt;
    for (auto& r : s.robots) r->advance(dt);
    s.world->stepSimulation(dt, 1, dt);
  }
  for (auto& r : s.robots) s.readBack(*r);
}

}  // namespace sim
}  // namespace rugbot_driver
