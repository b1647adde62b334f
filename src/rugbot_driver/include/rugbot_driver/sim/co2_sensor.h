// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

struct Co2Params {
  double rate = 2.0;           ///< [Hz]
  double decay_length = 0.8;   ///< the excess above background falls by e over this distance [m]
  double noise = 5.0;          ///< sigma [ppm]
  void validate() const;
};

/** @brief CO2 at a point: the world's background plus each victim's source, decaying with distance. */
class Co2Sensor {
 public:
  Co2Sensor(const Co2Params& params, uint32_t seed);
  double measure(const World& world, const Eigen::Vector3d& position);
  const Co2Params& params() const { return params_; }

 private:
  Co2Params params_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace sim
}  // namespace rugbot_driver
