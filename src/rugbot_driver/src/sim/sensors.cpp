// SPDX-License-Identifier: BSD-3-Clause
// The ray-cast and state sensors of the simulator.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rugbot_driver/sim/co2_sensor.h"
#include "rugbot_driver/sim/depth_camera.h"
#include "rugbot_driver/sim/events.h"
#include "rugbot_driver/sim/image_camera.h"
#include "rugbot_driver/sim/imu_sensor.h"
#include "rugbot_driver/sim/laser_sensor.h"

namespace rugbot_driver {
namespace sim {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void requireRate(double rate, const char* who) {
  require(std::isfinite(rate) && rate > 0.0 && rate <= 1000.0, std::string(who) + ": rate must be in (0, 1000] Hz");
}

/** Unit ray directions of a pinhole camera, row-major, x forward, y left, z up. */
std::vector<Eigen::Vector3f> pinholeDirections(int width, int height, double hfov) {
  std::vector<Eigen::Vector3f> d;
  d.reserve(static_cast<size_t>(width) * height);
  const double f = 0.5 * width / std::tan(0.5 * hfov);  // focal length [px]
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const double u = (c + 0.5) - 0.5 * width, v = (r + 0.5) - 0.5 * height;
      d.push_back(Eigen::Vector3f(static_cast<float>(f), static_cast<float>(-u), static_cast<float>(-v)).normalized());
    }
  return d;
}

void fillRays(const std::vector<Eigen::Vector3f>& local, const Eigen::Isometry3d& pose, float max_range,
              std::vector<Ray>* rays) {
  const Eigen::Matrix3f r = pose.rotation().cast<float>();
  const Eigen::Vector3f o = pose.translation().cast<float>();
  rays->resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    Ray& ray = (*rays)[i];
    ray.origin = o;
    ray.direction = r * local[i];
    ray.max_range = max_range;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
void LaserParams::validate() const {
  require(beams >= 2 && beams <= 100000, "laser: beams must be in [2, 100000]");
  require(angle_min < angle_max && angle_max - angle_min <= 2 * M_PI + 1e-9, "laser: need angle_min < angle_max within 360 deg");
  require(range_min >= 0.0 && range_min < range_max && std::isfinite(range_max), "laser: need 0 <= range_min < range_max");
  requireRate(rate, "laser");
  require(noise_floor >= 0.0 && noise_fraction >= 0.0, "laser: noise must be >= 0");
}

LaserSensor::LaserSensor(const LaserParams& params, uint32_t seed) : params_(params), rng_(seed) {
  params_.validate();
  for (int i = 0; i < params_.beams; ++i) {
    const double a = params_.angle_min + i * params_.increment();
    directions_.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
  }
}

void LaserSensor::scan(const RayCaster& caster, const Eigen::Isometry3d& pose, std::vector<float>* ranges) {
  fillRays(directions_, pose, static_cast<float>(params_.range_max), &rays_);
  hits_.resize(rays_.size());
  caster.cast(rays_.data(), hits_.data(), rays_.size());
  ranges->resize(rays_.size());
  for (size_t i = 0; i < rays_.size(); ++i) {
    const float n = noise_(rng_);  // drawn for every beam so the stream does not depend on hits
    if (!hits_[i].hit()) {
      (*ranges)[i] = kInf;  // REP 117: nothing within range_max
      continue;
    }
    const float d = hits_[i].distance;
    const float sigma = std::max(static_cast<float>(params_.noise_floor), static_cast<float>(params_.noise_fraction) * d);
    const float r = std::max(0.0f, d + sigma * n);
    if (r < params_.range_min)
      (*ranges)[i] = -kInf;  // REP 117: too close to measure
    else
      (*ranges)[i] = r > params_.range_max ? kInf : r;
  }
}

// ---------------------------------------------------------------------------------------------
void DepthCameraParams::validate() const {
  require(width > 0 && height > 0 && width * height <= 4000000, "depth camera: bad image size");
  require(horizontal_fov > 0.0 && horizontal_fov < M_PI && vertical_fov > 0.0 && vertical_fov < M_PI,
          "depth camera: fields of view must be in (0, 180) deg");
  require(range_min >= 0.0 && range_min < range_max && std::isfinite(range_max), "depth camera: need 0 <= range_min < range_max");
  requireRate(rate, "depth camera");
  require(baseline > 0.0 && disparity_sigma >= 0.0 && noise_floor >= 0.0 && noise_fraction >= 0.0,
          "depth camera: bad noise parameters");
  require(flying_pixel_probability >= 0.0 && flying_pixel_probability <= 1.0 && speckle_probability >= 0.0 &&
              speckle_probability <= 1.0,
          "depth camera: probabilities must be in [0, 1]");
}

DepthCamera::DepthCamera(const DepthCameraParams& params, uint32_t seed) : params_(params), rng_(seed) {
  params_.validate();
  // Square pixels are not assumed: the vertical field of view sets its own focal length.
  const double fx = 0.5 * params_.width / std::tan(0.5 * params_.horizontal_fov);
  const double fy = 0.5 * params_.height / std::tan(0.5 * params_.vertical_fov);
  for (int r = 0; r < params_.height; ++r)
    for (int c = 0; c < params_.width; ++c) {
      const double u = (c + 0.5 - 0.5 * params_.width) / fx, v = (r + 0.5 - 0.5 * params_.height) / fy;
      directions_.push_back(Eigen::Vector3f(1.0f, static_cast<float>(-u), static_cast<float>(-v)).normalized());
    }
}

void DepthCamera::capture(const RayCaster& caster, const Eigen::Isometry3d& pose, DepthFrame* frame) {
  const DepthCameraParams& p = params_;
  fillRays(directions_, pose, static_cast<float>(p.range_max), &rays_);
  hits_.resize(rays_.size());
  caster.cast(rays_.data(), hits_.data(), rays_.size());
  const int w = p.width, h = p.height;
  // Depth along the optical axis, with each sensor's noise.
  depth_.assign(rays_.size(), kNaN);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const float f = static_cast<float>(0.5 * w / std::tan(0.5 * p.horizontal_fov));
  for (size_t i = 0; i < rays_.size(); ++i) {
    const float n = unit(rng_), u = uniform(rng_), s = uniform(rng_);
    if (!hits_[i].hit()) continue;
    float z = hits_[i].distance * directions_[i].x();
    if (p.kind == DepthCameraParams::Kind::TimeOfFlight) {
      z += static_cast<float>(p.noise_floor + p.noise_fraction * hits_[i].distance) * n;
    } else {
      z += z * z * static_cast<float>(p.disparity_sigma / (f * p.baseline)) * n;
      if (u < p.speckle_probability) z = static_cast<float>(p.range_min + s * (p.range_max - p.range_min));
    }
    if (z / directions_[i].x() >= p.range_min && z / directions_[i].x() <= p.range_max) depth_[i] = z;
  }
  if (p.kind == DepthCameraParams::Kind::TimeOfFlight && p.flying_pixel_probability > 0.0) {
    // A time-of-flight pixel that straddles a depth edge mixes both returns: a "flying pixel".
    const std::vector<float> sharp = depth_;
    for (int r = 0; r < h; ++r)
      for (int c = 0; c + 1 < w; ++c) {
        const float a = sharp[r * w + c], b = sharp[r * w + c + 1];
        const float u = uniform(rng_), t = uniform(rng_);
        if (std::isnan(a) || std::isnan(b) || std::abs(a - b) < 0.2f || u >= p.flying_pixel_probability) continue;
        depth_[r * w + c] = a + t * (b - a);
      }
  }
  frame->width = w;
  frame->height = h;
  frame->points.resize(rays_.size());
  for (size_t i = 0; i < rays_.size(); ++i) {
    const float z = depth_[i];
    frame->points[i] = std::isnan(z) ? Eigen::Vector3f::Constant(kNaN) : Eigen::Vector3f(directions_[i] * (z / directions_[i].x()));
  }
}

// ---------------------------------------------------------------------------------------------
void ImageCameraParams::validate() const {
  require(width > 0 && height > 0 && width * height <= 4000000, "image camera: bad image size");
  require(horizontal_fov > 0.0 && horizontal_fov < M_PI, "image camera: horizontal_fov must be in (0, 180) deg");
  require(range_max > 0.0 && std::isfinite(range_max), "image camera: range_max must be > 0");
  requireRate(rate, "image camera");
  require(noise >= 0.0, "image camera: noise must be >= 0");
}

double ImageCameraParams::verticalFov() const {
  return 2.0 * std::atan(std::tan(0.5 * horizontal_fov) * height / width);
}

ImageCamera::ImageCamera(const ImageCameraParams& params, uint32_t seed)
    : params_(params), directions_(), rng_(seed) {
  params_.validate();
  directions_ = pinholeDirections(params_.width, params_.height, params_.horizontal_fov);
}

void ImageCamera::capture(const RayCaster& caster, const World& world, const Eigen::Isometry3d& pose,
                          ImageFrame* frame) {
  fillRays(directions_, pose, static_cast<float>(params_.range_max), &rays_);
  hits_.resize(rays_.size());
  caster.cast(rays_.data(), hits_.data(), rays_.size());
  frame->width = params_.width;
  frame->height = params_.height;
  std::normal_distribution<float> unit(0.0f, 1.0f);
  const float sigma = static_cast<float>(params_.noise);
  if (params_.kind == ImageCameraParams::Kind::Thermal) {
    frame->rgb.clear();
    frame->celsius.resize(rays_.size());
    for (size_t i = 0; i < rays_.size(); ++i) {
      const float n = unit(rng_);
      const double t = hits_[i].hit() ? surfaceOf(world, hits_[i]).temperature : world.ambient_temperature;
      frame->celsius[i] = static_cast<float>(t) + sigma * n;
    }
    return;
  }
  frame->celsius.clear();
  frame->rgb.resize(3 * rays_.size());
  for (size_t i = 0; i < rays_.size(); ++i) {
    Eigen::Vector3f c(0.08f, 0.08f, 0.08f);
    if (hits_[i].hit()) {
      const float lambert = std::abs(hits_[i].normal.dot(rays_[i].direction));
      const float falloff = 1.0f / (1.0f + 0.05f * hits_[i].distance * hits_[i].distance);
      c = surfaceOf(world, hits_[i]).color * ((0.25f + 0.75f * lambert) * falloff);
    }
    for (int k = 0; k < 3; ++k) {
      const float v = 255.0f * c[k] + sigma * unit(rng_);
      frame->rgb[3 * i + k] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
}

// ---------------------------------------------------------------------------------------------
void ImuParams::validate() const {
  requireRate(rate, "imu");
  require(gyro_noise >= 0.0 && gyro_bias_walk >= 0.0 && accel_noise >= 0.0 && orientation_noise >= 0.0,
          "imu: noise must be >= 0");
}

ImuSensor::ImuSensor(const ImuParams& params, uint32_t seed) : params_(params), rng_(seed) { params_.validate(); }

ImuSample ImuSensor::sample(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& angular_velocity_world,
                            const Eigen::Vector3d& acceleration_world, double dt) {
  const Eigen::Vector3d walk(unit_(rng_), unit_(rng_), unit_(rng_));
  const Eigen::Vector3d rate_noise(unit_(rng_), unit_(rng_), unit_(rng_));
  const Eigen::Vector3d accel_noise(unit_(rng_), unit_(rng_), unit_(rng_));
  const double roll_noise = unit_(rng_), pitch_noise = unit_(rng_);
  bias_ += params_.gyro_bias_walk * std::sqrt(std::max(dt, 0.0)) * walk;
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  ImuSample s;
  s.angular_velocity = r.transpose() * angular_velocity_world + bias_ + params_.gyro_noise * rate_noise;
  // Heading integrates the yaw bias (no magnetometer in an arena); roll and pitch stay referenced.
  yaw_drift_ += bias_.z() * dt;
  const Eigen::Quaterniond drift(Eigen::AngleAxisd(yaw_drift_, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond tilt_noise(Eigen::AngleAxisd(params_.orientation_noise * roll_noise, Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(params_.orientation_noise * pitch_noise, Eigen::Vector3d::UnitY()));
  s.orientation = (drift * orientation * tilt_noise).normalized();
  s.linear_acceleration = r.transpose() * (acceleration_world + Eigen::Vector3d(0, 0, 9.81)) + params_.accel_noise * accel_noise;
  return s;
}

// ---------------------------------------------------------------------------------------------
// ---------------------------------------------------------------------------------------------
void Co2Params::validate() const {
  requireRate(rate, "co2");
  require(decay_length > 0.0 && noise >= 0.0, "co2: decay_length must be > 0 and noise >= 0");
}

Co2Sensor::Co2Sensor(const Co2Params& params, uint32_t seed) : params_(params), rng_(seed) { params_.validate(); }

double Co2Sensor::measure(const World& world, const Eigen::Vector3d& position) {
  double ppm = world.co2_background;
  for (const Victim& v : world.victims) ppm += v.co2 * std::exp(-(position - v.position).norm() / params_.decay_length);
  return std::max(0.0, ppm + params_.noise * noise_(rng_));
}

// ---------------------------------------------------------------------------------------------
const char* eventName(SimEvent::Type type) {
  switch (type) {
    case SimEvent::Type::Collision: return "collision";
    case SimEvent::Type::Fall: return "fall";
    case SimEvent::Type::TipOver: return "tip_over";
  }
  return "?";
}

void EventDetector::update(double time, const RobotState& state, std::vector<SimEvent>* events) {
  for (const auto& name : state.collisions)
    if (std::find(touching_.begin(), touching_.end(), name) == touching_.end())
      events->push_back(SimEvent{SimEvent::Type::Collision, time, name, 0.0});
  touching_ = state.collisions;

  // A fall: all contact lost, or the base dropping with most of gravity's acceleration (tipping
  // over a ledge keeps a track on its edge). It ends when the descent stops.
  const double z = state.pose.translation().z();
  const double vz = state.linear_velocity.z();
  const double az = last_time_ >= 0 && time > last_time_ ? (vz - last_vz_) / (time - last_time_) : 0.0;
  last_vz_ = vz;
  last_time_ = time;
  if (!airborne_ && (!state.in_contact || (vz < -0.3 && az < -4.0))) {
    airborne_ = true;
    fall_start_z_ = z;
  } else if (airborne_ && state.in_contact && vz > -0.05) {
    airborne_ = false;
    const double height = fall_start_z_ - z;
    if (height >= min_fall) events->push_back(SimEvent{SimEvent::Type::Fall, time, "landed", height});
  }

  const double up = state.pose.linear()(2, 2);  // body z against world z
  if (up < std::cos(max_tilt)) {
    if (tilted_since_ < 0) tilted_since_ = time;
    if (!tipped_ && time - tilted_since_ >= tip_time) {
      tipped_ = true;
      events->push_back(SimEvent{SimEvent::Type::TipOver, time, "tilted past " + std::to_string(max_tilt) + " rad", 0.0});
    }
  } else {
    tilted_since_ = -1.0;
    tipped_ = false;
  }
}

}  // namespace sim
}  // namespace rugbot_driver
