// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "rugbot_driver/sim/ray_caster.h"

namespace rugbot_driver {
namespace sim {

/** @brief A range camera: pinhole rays, x forward in the sensor frame (REP 103 body frame). */
struct DepthCameraParams {
  enum class Kind { TimeOfFlight, Stereo };
  Kind kind = Kind::TimeOfFlight;
  int width = 176;                   ///< SwissRanger SR-3000
  int height = 144;
  double horizontal_fov = 0.829;     ///< [rad] 47.5 deg
  double vertical_fov = 0.691;       ///< [rad] 39.6 deg
  double range_min = 0.3;            ///< [m]
  double range_max = 7.5;            ///< [m]
  double rate = 5.0;                 ///< [Hz]
  // Time of flight: sigma = noise_floor + noise_fraction * range, and mixed ("flying") pixels
  // between the two depths at an edge.
  double noise_floor = 0.005;
  double noise_fraction = 0.005;
  double flying_pixel_probability = 0.5;  ///< of a pixel at a depth edge
  // Stereo: depth from disparity, sigma_z = z^2 sigma_d / (f B), and isolated speckle.
  double baseline = 0.09;              ///< [m] STOC
  double disparity_sigma = 0.15;       ///< [px] at this width
  double speckle_probability = 0.002;  ///< an outlier at a random depth
  void validate() const;
};

/** @brief An organised cloud in the sensor frame; NaN where a pixel has no range. */
struct DepthFrame {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> points;  ///< row-major, width * height
};

class DepthCamera {
 public:
  DepthCamera(const DepthCameraParams& params, uint32_t seed);
  void capture(const RayCaster& caster, const Eigen::Isometry3d& pose, DepthFrame* frame);
  const DepthCameraParams& params() const { return params_; }

 private:
  DepthCameraParams params_;
  std::vector<Eigen::Vector3f> directions_;  // unit, sensor frame
  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::vector<float> depth_;
  std::mt19937 rng_;
};

}  // namespace sim
}  // namespace rugbot_driver
