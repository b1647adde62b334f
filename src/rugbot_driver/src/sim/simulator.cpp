// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "rugbot_driver/sim/ray_caster.h"
#include "rugbot_driver/track_odometry.h"

namespace rugbot_driver {
namespace sim {

DepthCameraParams stereoDefaults() {
  DepthCameraParams p;
  p.kind = DepthCameraParams::Kind::Stereo;
  p.width = 160;
  p.height = 120;
  p.horizontal_fov = 1.047;  // 60 deg
  p.vertical_fov = 0.82;     // 47 deg
  p.range_min = 0.5;
  p.range_max = 8.0;
  p.rate = 5.0;
  return p;
}

ImageCameraParams thermalDefaults() {
  ImageCameraParams p;
  p.kind = ImageCameraParams::Kind::Thermal;
  p.width = 160;
  p.height = 120;
  p.horizontal_fov = 0.785;  // 45 deg
  p.rate = 5.0;
  p.noise = 0.1;
  return p;
}

void SimulatorParams::validate() const {
  if (!(physics_rate >= 50.0 && physics_rate <= 2000.0))
    throw std::invalid_argument("physics_rate must be in [50, 2000] Hz");
  if (!(odom_rate > 0.0 && odom_rate <= physics_rate)) throw std::invalid_argument("odom_rate must be in (0, physics_rate]");
  if (!(motor_rate > 0.0 && motor_rate <= physics_rate))
    throw std::invalid_argument("motor_rate must be in (0, physics_rate]");
  if (!(cmd_timeout > 0.0)) throw std::invalid_argument("cmd_timeout must be > 0");
  robot.validate();
  front_laser.validate();
  down_laser.validate();
  imu.validate();
  swissranger.validate();
  stereo.validate();
  webcam.validate();
  thermal.validate();
  co2.validate();
  if (swissranger.kind != DepthCameraParams::Kind::TimeOfFlight || stereo.kind != DepthCameraParams::Kind::Stereo)
    throw std::invalid_argument("swissranger must be a time-of-flight camera and stereo a stereo camera");
  if (webcam.kind != ImageCameraParams::Kind::Colour || thermal.kind != ImageCameraParams::Kind::Thermal)
    throw std::invalid_argument("webcam must be a colour camera and thermal a thermal camera");
}

namespace {

TrackDriveParams driveParams(const RobotParams& r) {
  TrackDriveParams d;
  d.track_separation = r.track_separation;
  d.max_track_speed = r.max_track_speed;
  d.min_flipper = r.min_flipper;
  d.max_flipper = r.max_flipper;
  return d;
}

uint64_t periodTicks(double physics_rate, double rate) {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(physics_rate / rate)));
}

// Each noise source gets its own stream, so switching the cameras off leaves the lasers' noise
// unchanged.
uint32_t streamSeed(uint32_t seed, uint32_t stream) { return seed * 7919u + stream * 104729u + 1u; }

/** One robot's sensors, odometry and command state; stream seeds differ per robot. */
struct RobotUnit {
  RobotUnit(const SimulatorParams& p, uint32_t stream_base)
      : front(p.front_laser, streamSeed(p.seed, stream_base + 1)),
        down(p.down_laser, streamSeed(p.seed, stream_base + 2)),
        imu(p.imu, streamSeed(p.seed, stream_base + 3)),
        swissranger(p.swissranger, streamSeed(p.seed, stream_base + 4)),
        stereo(p.stereo, streamSeed(p.seed, stream_base + 5)),
        webcam(p.webcam, streamSeed(p.seed, stream_base + 6)),
        thermal(p.thermal, streamSeed(p.seed, stream_base + 7)),
        co2(p.co2, streamSeed(p.seed, stream_base + 8)) {}

  LaserSensor front, down;
  ImuSensor imu;
  DepthCamera swissranger, stereo;
  ImageCamera webcam, thermal;
  Co2Sensor co2;
  TrackOdometry odometry;
  EventDetector events;
  TrackSpeeds command;
  double last_command_time = 0.0;
  bool commanded = false;
  Eigen::Vector3d last_velocity = Eigen::Vector3d::Zero();
  double last_imu_time = 0.0;
  ImuSample last_imu;
  bool have_imu = false;  ///< last_imu holds a reading
};

/** What other robots' sensors see of a Rugbot: its base's footprint, up to its sensor head. */
Eigen::Vector3d robotBox(const SimulatorParams& p) {
  const RobotParams& r = p.robot;
  double top = r.chassis_clearance + r.chassis_height;
  for (const Eigen::Isometry3d* m : {&p.mounts.laser_front, &p.mounts.laser_down, &p.mounts.swissranger,
                                     &p.mounts.stereo, &p.mounts.camera, &p.mounts.thermal})
    top = std::max(top, m->translation().z() + 0.05);
  return Eigen::Vector3d(r.track_length, r.track_separation + r.track_width, top);
}

}  // namespace

struct Simulator::Impl {
  Impl(const World& world, const SimulatorParams& p, const std::vector<Eigen::Isometry3d>& starts)
      : caster(world, starts.size(), robotBox(p)), physics(world, p.robot, starts), drive(driveParams(p.robot)) {
    // Robot 0's streams are those of the one-robot simulator, so its runs do not change.
    for (size_t r = 0; r < starts.size(); ++r) units.push_back(std::make_unique<RobotUnit>(p, 16u * r));
  }

  RayCaster caster;
  Physics physics;
  TrackDrive drive;
  std::vector<std::unique_ptr<RobotUnit>> units;
};

Simulator::Simulator(World world, const SimulatorParams& params)
    : Simulator(world, params, std::vector<Eigen::Isometry3d>{world.robot_start}) {}

Simulator::Simulator(World world, const SimulatorParams& params, const std::vector<Eigen::Isometry3d>& starts)
    : world_(std::move(world)), params_(params) {
  params_.validate();
  if (starts.empty()) throw std::invalid_argument("the simulator needs at least one robot");
  impl_ = std::make_unique<Impl>(world_, params_, starts);
  outs_.resize(starts.size());
  for (size_t r = 0; r < starts.size(); ++r) outs_[r].robot = impl_->physics.state(r);
}

Simulator::~Simulator() = default;

size_t Simulator::robots() const { return outs_.size(); }

const TrackDrive& Simulator::drive() const { return impl_->drive; }

double Simulator::effectiveRate(double rate) const {
  return params_.physics_rate / static_cast<double>(periodTicks(params_.physics_rate, rate));
}

bool Simulator::command(size_t robot, const TrackSpeeds& speeds) {
  RobotUnit& u = *impl_->units.at(robot);
  TrackSpeeds s = speeds;
  const bool clamped = impl_->drive.clamp(&s, impl_->physics.state(robot).flipper);
  u.command = s;
  u.last_command_time = time();
  u.commanded = true;
  impl_->physics.command(robot, s.left, s.right, s.flipper);
  return clamped;
}

const SimOutput& Simulator::step() {
  Impl& s = *impl_;
  const double dt = 1.0 / params_.physics_rate;
  for (size_t r = 0; r < robots(); ++r) {
    RobotUnit& u = *s.units[r];
    if (u.commanded && time() - u.last_command_time > params_.cmd_timeout) {
      // Deadman: a silent commander must not leave the robot driving.
      u.command.left = u.command.right = 0.0;
      s.physics.command(r, 0.0, 0.0, u.command.flipper);
      u.commanded = false;
    }
  }

  // Moving victims move before the physics step so every sensor of this step sees one world.
  ++tick_;
  const double t = time();
  std::vector<Eigen::Vector3d> victims(world_.victims.size());
  bool moved = robots() > 1;
  for (size_t i = 0; i < world_.victims.size(); ++i) {
    const Victim& v = world_.victims[i];
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    if (v.motion > 0.0) {
      offset.z() = v.motion * std::sin(2.0 * M_PI * t / v.period);
      s.caster.setVictimOffset(static_cast<int>(i), offset.cast<float>());
      moved = true;
    }
    victims[i] = v.position + offset;
  }

  s.physics.step(dt);
  for (size_t r = 0; r < robots(); ++r) s.caster.setRobotPose(r, s.physics.state(r).pose);
  if (moved) s.caster.commit();
  for (size_t r = 0; r < robots(); ++r) {
    outs_[r].victims = victims;
    sense(r, t, dt);
  }
  s.caster.lookFrom(-1);
  return outs_[0];
}

void Simulator::sense(size_t robot, double t, double dt) {
  Impl& s = *impl_;
  RobotUnit& u = *s.units[robot];
  SimOutput& out = outs_[robot];
  s.caster.lookFrom(static_cast<int>(robot));
  out.time = t;
  out.robot = s.physics.state(robot);
  out.events.clear();
  u.events.update(t, out.robot, &out.events);

  const Eigen::Isometry3d& base = out.robot.pose;
  auto due = [&](double rate) { return tick_ % periodTicks(params_.physics_rate, rate) == 0; };

  out.imu = due(params_.imu.rate);
  const Eigen::Vector3d accel = (out.robot.linear_velocity - u.last_velocity) / dt;
  u.last_velocity = out.robot.linear_velocity;
  if (out.imu) {
    const Eigen::Quaterniond q((base * params_.mounts.imu).rotation());
    out.imu_sample = u.imu.sample(q, out.robot.angular_velocity, accel, t - u.last_imu_time);
    u.last_imu_time = t;
    u.last_imu = out.imu_sample;
    u.have_imu = true;
  }
  out.odom = due(params_.odom_rate);
  {
    // The odometry integrates every step, with the latest gyro reading (as the Cube does), from
    // the first one on: the first step comes before it, and its heading of 0 had made odom's yaw
    // the start yaw (a robot put down facing west started at odom yaw pi, not 0).
    if (u.have_imu) {
      const Eigen::Matrix3d r = u.last_imu.orientation.toRotationMatrix() * params_.mounts.imu.rotation().transpose();
      const double yaw = std::atan2(r(1, 0), r(0, 0));
      const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
      u.odometry.update(out.robot.left.belt_speed, out.robot.right.belt_speed, yaw, pitch, dt);
    }
    out.odometry = OdometrySample{u.odometry.x(), u.odometry.y(), u.odometry.yaw(), u.odometry.linear(),
                                  u.odometry.angular()};
  }
  out.motor = due(params_.motor_rate);
  if (out.motor) {
    out.motors.left = out.robot.left;
    out.motors.right = out.robot.right;
    out.motors.flipper = out.robot.flipper;
    out.motors.flipper_current = out.robot.flipper_current;
    out.motors.battery_voltage = params_.robot.battery_voltage;
  }
  out.front_scan = due(params_.front_laser.rate);
  if (out.front_scan) u.front.scan(s.caster, base * params_.mounts.laser_front, &out.front_ranges);
  out.down_scan = due(params_.down_laser.rate);
  if (out.down_scan) u.down.scan(s.caster, base * params_.mounts.laser_down, &out.down_ranges);
  out.co2 = due(params_.co2.rate);
  if (out.co2) out.co2_ppm = u.co2.measure(world_, (base * params_.mounts.co2).translation());

  out.swissranger = params_.cameras && due(params_.swissranger.rate);
  if (out.swissranger) u.swissranger.capture(s.caster, base * params_.mounts.swissranger, &out.swissranger_frame);
  out.stereo = params_.cameras && due(params_.stereo.rate);
  if (out.stereo) u.stereo.capture(s.caster, base * params_.mounts.stereo, &out.stereo_frame);
  out.webcam = params_.cameras && due(params_.webcam.rate);
  if (out.webcam) u.webcam.capture(s.caster, world_, base * params_.mounts.camera, &out.webcam_frame);
  out.thermal = params_.cameras && due(params_.thermal.rate);
  if (out.thermal) u.thermal.capture(s.caster, world_, base * params_.mounts.thermal, &out.thermal_frame);
}

void Simulator::run(double seconds) {
  const uint64_t steps = static_cast<uint64_t>(std::llround(seconds * params_.physics_rate));
  for (uint64_t i = 0; i < steps; ++i) step();
}

}  // namespace sim
}  // namespace rugbot_driver
