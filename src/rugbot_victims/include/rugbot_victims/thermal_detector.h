// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "rugbot_victims/blob.h"

namespace rugbot_victims {

struct ThermalParams {
  double min_temperature = 30.0;    ///< [deg C] the human band (skin through clothes to core)
  double max_temperature = 40.0;
  double decoy_temperature = 45.0;  ///< a warm region touching anything hotter is a heater, not a person
  double min_area = 0.003;          ///< fraction of the image a blob covers at least
  int decoy_margin = 2;             ///< [pixels] around a blob searched for hotter pixels
  void validate() const;
};

/**
 * Warm victims in a thermal image (CV_32FC1, deg C; paper Sec. III-D.4): connected regions within
 * the human band of at least `min_area`. A region with a pixel hotter than `decoy_temperature`
 * within `decoy_margin` of it is the rim of a hotter object (a heater, an engine) and rejected,
 * as is anything whose own peak is outside the band.
 */
class ThermalDetector {
 public:
  explicit ThermalDetector(const ThermalParams& params);
  /** @brief The victims' blobs; `decoys` (optional) receives the rejected hot regions. */
  std::vector<Blob> detect(const cv::Mat& celsius, std::vector<Blob>* decoys = nullptr) const;

 private:
  ThermalParams params_;
};

}  // namespace rugbot_victims
