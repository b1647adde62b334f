// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/simulator.h"

#include <cmath>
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

}  // namespace

struct Simulator::Impl {
  Impl(const World& world, const SimulatorParams& p)
      : caster(world),
        physics(world, p.robot, world.robot_start),
        drive(driveParams(p.robot)),
        front(p.front_laser, streamSeed(p.seed, 1)),
        down(p.down_laser, streamSeed(p.seed, 2)),
        imu(p.imu, streamSeed(p.seed, 3)),
        swissranger(p.swissranger, streamSeed(p.seed, 4)),
        stereo(p.stereo, streamSeed(p.seed, 5)),
        webcam(p.webcam, streamSeed(p.seed, 6)),
        thermal(p.thermal, streamSeed(p.seed, 7)),
        co2(p.co2, streamSeed(p.seed, 8)) {}

  RayCaster caster;
  Physics physics;
  TrackDrive drive;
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
};

Simulator::Simulator(World world, const SimulatorParams& params) : world_(std::move(world)), params_(params) {
  params_.validate();
  impl_ = std::make_unique<Impl>(world_, params_);
  out_.robot = impl_->physics.state();
}

Simulator::~Simulator() = default;

const TrackDrive& Simulator::drive() const { return impl_->drive; }

double Simulator::effectiveRate(double rate) const {
  return params_.physics_rate / static_cast<double>(periodTicks(params_.physics_rate, rate));
}

bool Simulator::command(const TrackSpeeds& speeds) {
  TrackSpeeds s = speeds;
  const bool clamped = impl_->drive.clamp(&s, impl_->physics.state().flipper);
  impl_->command = s;
  impl_->last_command_time = time();
  impl_->commanded = true;
  impl_->physics.command(s.left, s.right, s.flipper);
  return clamped;
}

const SimOutput& Simulator::step() {
  Impl& s = *impl_;
  const double dt = 1.0 / params_.physics_rate;
  if (s.commanded && time() - s.last_command_time > params_.cmd_timeout) {
    // Deadman: a silent commander must not leave the robot driving.
    s.command.left = s.command.right = 0.0;
    s.physics.command(0.0, 0.0, s.command.flipper);
    s.commanded = false;
  }

  // Moving victims move before the physics step so every sensor of this step sees one world.
  ++tick_;
  const double t = time();
  out_.victims.resize(world_.victims.size());
  bool moved = false;
  for (size_t i = 0; i < world_.victims.size(); ++i) {
    const Victim& v = world_.victims[i];
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    if (v.motion > 0.0) {
      offset.z() = v.motion * std::sin(2.0 * M_PI * t / v.period);
      s.caster.setVictimOffset(static_cast<int>(i), offset.cast<float>());
      moved = true;
    }
    out_.victims[i] = v.position + offset;
  }
  if (moved) s.caster.commit();

  s.physics.step(dt);
  out_.time = t;
  out_.robot = s.physics.state();
  out_.events.clear();
  s.events.update(t, out_.robot, &out_.events);

  const Eigen::Isometry3d& base = out_.robot.pose;
  auto due = [&](double rate) { return tick_ % periodTicks(params_.physics_rate, rate) == 0; };

  out_.imu = due(params_.imu.rate);
  const Eigen::Vector3d accel = (out_.robot.linear_velocity - s.last_velocity) / dt;
  s.last_velocity = out_.robot.linear_velocity;
  if (out_.imu) {
    const Eigen::Quaterniond q((base * params_.mounts.imu).rotation());
    out_.imu_sample = s.imu.sample(q, out_.robot.angular_velocity, accel, t - s.last_imu_time);
    s.last_imu_time = t;
    s.last_imu = out_.imu_sample;
  }
  out_.odom = due(params_.odom_rate);
  {
    // The odometry integrates every step, with the latest gyro reading (as the Cube does).
    const Eigen::Matrix3d r = s.last_imu.orientation.toRotationMatrix() * params_.mounts.imu.rotation().transpose();
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    s.odometry.update(out_.robot.left.belt_speed, out_.robot.right.belt_speed, yaw, pitch, dt);
    out_.odometry = OdometrySample{s.odometry.x(), s.odometry.y(), s.odometry.yaw(), s.odometry.linear(),
                                   s.odometry.angular()};
  }
  out_.motor = due(params_.motor_rate);
  if (out_.motor) {
    out_.motors.left = out_.robot.left;
    out_.motors.right = out_.robot.right;
    out_.motors.flipper = out_.robot.flipper;
    out_.motors.flipper_current = out_.robot.flipper_current;
    out_.motors.battery_voltage = params_.robot.battery_voltage;
  }
  out_.front_scan = due(params_.front_laser.rate);
  if (out_.front_scan) s.front.scan(s.caster, base * params_.mounts.laser_front, &out_.front_ranges);
  out_.down_scan = due(params_.down_laser.rate);
  if (out_.down_scan) s.down.scan(s.caster, base * params_.mounts.laser_down, &out_.down_ranges);
  out_.co2 = due(params_.co2.rate);
  if (out_.co2) out_.co2_ppm = s.co2.measure(world_, (base * params_.mounts.co2).translation());

  out_.swissranger = params_.cameras && due(params_.swissranger.rate);
  if (out_.swissranger) s.swissranger.capture(s.caster, base * params_.mounts.swissranger, &out_.swissranger_frame);
  out_.stereo = params_.cameras && due(params_.stereo.rate);
  if (out_.stereo) s.stereo.capture(s.caster, base * params_.mounts.stereo, &out_.stereo_frame);
  out_.webcam = params_.cameras && due(params_.webcam.rate);
  if (out_.webcam) s.webcam.capture(s.caster, world_, base * params_.mounts.camera, &out_.webcam_frame);
  out_.thermal = params_.cameras && due(params_.thermal.rate);
  if (out_.thermal) s.thermal.capture(s.caster, world_, base * params_.mounts.thermal, &out_.thermal_frame);
  return out_;
}

void Simulator::run(double seconds) {
  const uint64_t steps = static_cast<uint64_t>(std::llround(seconds * params_.physics_rate));
  for (uint64_t i = 0; i < steps; ++i) step();
}

}  // namespace sim
}  // namespace rugbot_driver
