// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "rugbot_driver/sim/ray_caster.h"
#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

/** @brief A pinhole camera rendered by ray casting; x forward in the sensor frame. */
struct ImageCameraParams {
  enum class Kind { Colour, Thermal };
  Kind kind = Kind::Colour;
  int width = 160;
  int height = 120;
  double horizontal_fov = 1.047;  ///< [rad] 60 deg
  double rate = 5.0;              ///< [Hz]
  double range_max = 20.0;        ///< [m]
  double noise = 2.0;             ///< colour: sigma in 8-bit levels; thermal: [deg C]
  void validate() const;
  double verticalFov() const;
};

/** @brief Row-major pixels: rgb8 (3 bytes a pixel) or 32FC1 degrees Celsius. */
struct ImageFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  std::vector<float> celsius;
};

/**
 * Colour: each pixel is the hit surface's colour lit by a lamp at the camera (Lambert with an
 * ambient floor), so faces and victims stand out; nothing hit is dark grey. Thermal: the hit
 * surface's temperature, the world's ambient temperature where nothing is hit.
 */
class ImageCamera {
 public:
  ImageCamera(const ImageCameraParams& params, uint32_t seed);
  void capture(const RayCaster& caster, const World& world, const Eigen::Isometry3d& pose, ImageFrame* frame);
  const ImageCameraParams& params() const { return params_; }

 private:
  ImageCameraParams params_;
  std::vector<Eigen::Vector3f> directions_;
  std::vector<Ray> rays_;
  std::vector<RayHit> hits_;
  std::mt19937 rng_;
};

}  // namespace sim
}  // namespace rugbot_driver
