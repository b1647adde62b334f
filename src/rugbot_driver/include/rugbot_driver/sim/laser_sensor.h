// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "rugbot_driver/sim/ray_caster.h"

namespace rugbot_driver {
namespace sim {

/** @brief A planar scanner. Defaults: the Hokuyo URG-04LX of the paper (682 beams, 240 deg). */
struct LaserParams {
  int beams = 682;
  double angle_min = -2.0943951;  ///< [rad], beam 0 (right)
  double angle_max = 2.0943951;   ///< [rad], the last beam (left)
  double range_min = 0.02;        ///< [m]
  double range_max = 5.6;         ///< [m]
  double rate = 10.0;             ///< [Hz]
  double noise_floor = 0.01;      ///< range noise sigma [m] up to 1 m ...
  double noise_fraction = 0.01;   ///< ... and this fraction of the range beyond
  void validate() const;
  double increment() const { return (angle_max - angle_min) / (beams - 1); }
};

/**
 * Casts one scan from the laser's pose in the world. Ranges follow REP 117: no return within
 * range_max is +Inf, a return closer than range_min is -Inf; noise is seeded, so a scan is a
 * function of the world, the pose and the seed.
 */
class LaserSensor {
 public:
  LaserSensor(const LaserParams& params, uint32_t seed);
  void scan(const RayCaster& caster, const Eigen::Isometry3d& pose, std::vector<float>* ranges);
  const LaserParams& params() const { return params_; }

 private:
  LaserParams params_;
  std::vector<Eigen::Vector3f> directions_;  // in the laser frame
  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::mt19937 rng_;
  std::normal_distribution<float> noise_{0.0f, 1.0f};
};

}  // namespace sim
}  // namespace rugbot_driver
