// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rugbot_perception/laser_scan.h"

namespace rugbot_perception {

/** @brief Remark 3.2's bands (SI) and the beams the paper uses (-50..+50 deg). */
struct InclinedLaserParams {
  double max_beam_angle = 0.8726646;   ///< |a| of the beams used [rad] (50 deg)
  double front_half_angle = 0.2617994; ///< |a| below this is the front, beyond left/right [rad]
  double obstacle_min = 0.03;          ///< h_l^o [m]: lower obstacles are ignored
  double obstacle_max = 0.13;          ///< h_u^o [m]: severity 1 from here (the wheel radius)
  double fall_min = 0.04;              ///< h_l^f [m]
  double fall_max = 0.18;              ///< h_u^f [m]
  /// [m] A fall raises DITCH only where its beam meets the ground within this of the laser's
  /// centre line: in the robot's way forward (half its 0.64 m width and a margin). Further out it
  /// is a side severity only: the side beams reach 0.5-0.75 m out, past a ramp's open side to the
  /// floor below, which the robot drives beside, not into. Turning brings a drop into the swath.
  double swath_half_width = 0.40;
  /// Heights are the median of this many neighbouring beams (odd; 1 = none) before the bands:
  /// a single beam's noise (1 cm on a URG-04LX, so 3 sigma on 284 beams happens every scan)
  /// must not raise a 3 cm obstacle, while anything a few beams wide (1-2 cm) still counts.
  int median_beams = 5;
  void validate() const;
};

/**
 * @brief Where the inclined laser sits, from tf (the URDF), never a second copy: its height
 * above the ground plane of base_link (h_LRFD) and its tilt below the horizontal (Fig. 10's b).
 */
struct InclinedLaserMount {
  double height = 0.40;       ///< [m]
  double tilt = 1.343903524;  ///< [rad] 77 deg
};

/** @brief Obstacle and fall severities per direction, and the flags they set. */
struct InclinedHazards {
  double obstacle_front = 0.0, obstacle_left = 0.0, obstacle_right = 0.0;
  double fall_front = 0.0, fall_left = 0.0, fall_right = 0.0;
  bool obstacle = false;  ///< some beam saw a step up of at least obstacle_min
  bool ditch = false;     ///< a beam in the swath saw a drop of at least fall_min (or no floor at all)
  bool blind = false;     ///< a direction had no usable beam: its obstacle severity is 1
  double highest = 0.0;   ///< [m] the highest rise of the median-filtered heights (0: none)
  double deepest = 0.0;   ///< [m] the deepest fall in the swath, positive (0: none; no floor: infinity)
};

/**
 * Heights of the ground in front of the robot from the inclined laser by Eq. (1), written with
 * the tilt below the horizontal: h = h_LRFD - d_b cos(a) sin(b + pitch) - c_i, positive for an
 * obstacle and negative for a fall; c_i is beam i's flat-ground calibration and the robot's pitch
 * (REP 103: positive nose down) is added to the tilt as the paper prefers. Severities follow
 * Remark 3.2. A beam with no return within range (+Inf) looking at where the floor should be
 * means there is no floor: a fall of severity 1; -Inf (too close) is an obstacle of severity 1;
 * NaN and out-of-range codes are ignored. Every beam gives the directional severities; only those
 * meeting the ground within swath_half_width of the centre line give DITCH (see there).
 */
class InclinedLaserHazards {
 public:
  InclinedLaserHazards(const InclinedLaserParams& params, const InclinedLaserMount& mount);

  /** @brief Per-beam heights [m] by Eq. (1); NaN for beams not used or without a measurement. */
  std::vector<double> heights(const LaserScan& scan, double pitch) const;
  /**
   * @brief Severities per direction from the median-filtered heights. A direction without a
   * single usable beam is blind: an obstacle of severity 1, never a free path.
   */
  InclinedHazards compute(const LaserScan& scan, double pitch) const;

  /**
   * @brief Flat-ground calibration: the mean uncalibrated height of each beam over `scans`
   * taken standing on flat ground. Beams never measured keep 0.
   */
  static std::vector<double> calibrate(const InclinedLaserHazards& uncalibrated, const std::vector<LaserScan>& scans,
                                       double pitch);
  void setCalibration(std::vector<double> offsets) { calibration_ = std::move(offsets); }
  const std::vector<double>& calibration() const { return calibration_; }
  /** @brief Plain text, one offset [m] a line; throws std::runtime_error naming the file. */
  void saveCalibration(const std::string& path) const;
  void loadCalibration(const std::string& path);

  const InclinedLaserParams& params() const { return params_; }
  void setMount(const InclinedLaserMount& mount) { mount_ = mount; }

 private:
  /** heights(), and each used beam's lateral offset [m] where it meets the ground (the flat
   *  ground's for a beam without a return). */
  std::vector<double> heights(const LaserScan& scan, double pitch, std::vector<double>* lateral) const;

  InclinedLaserParams params_;
  InclinedLaserMount mount_;
  std::vector<double> calibration_;  // applied only when its size is the scan's beam count
};

}  // namespace rugbot_perception
