// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rugbot_mapping/pose2d.h"

namespace rugbot_mapping {

/** @brief A scan's endpoints in the sensor frame [m], and which of them are real returns. */
struct ScanPoints {
  std::vector<double> x, y;
  std::vector<bool> hit;  ///< false: no return within range, the beam clipped at max_range (free only)
};

struct GridParams {
  double resolution = 0.05;     ///< [m]
  double hit = 0.85, miss = 0.40;  ///< probabilities of a hit and a pass-through
  double clamp = 3.5;           ///< |log-odds| limit, so that a changed world can be remapped
  void validate() const;
};

/**
 * A log-odds occupancy grid that grows to hold whatever is inserted: each beam marks the cells it
 * crosses free (Bresenham) and its endpoint occupied, clipped returns only free.
 */
class OccupancyGrid {
 public:
  explicit OccupancyGrid(const GridParams& params);

  void insert(const ScanPoints& scan, const Pose2D& sensor_pose);
  /**
   * @brief Only the hits, each with the last `free_length` [m] of its beam free: a map to match
   * against (the matchers look at the cells by the walls), at a fraction of the cost of whole beams.
   */
  void insertHits(const ScanPoints& scan, const Pose2D& sensor_pose, double free_length);
  /** @brief Occupancy probability at a world point, 0.5 where unknown. */
  double probability(double x, double y) const;
  /** @brief Log-odds of cell (i, j), 0 where unknown or outside. Inline: the matchers call it per beam. */
  float logOdds(int i, int j) const {
    return (i >= 0 && j >= 0 && i < width_ && j < height_) ? log_odds_[static_cast<std::size_t>(j) * width_ + i] : 0.0f;
  }
  bool known(int i, int j) const {
    return i >= 0 && j >= 0 && i < width_ && j < height_ && known_[static_cast<std::size_t>(j) * width_ + i];
  }

  int width() const { return width_; }
  int height() const { return height_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  double resolution() const { return params_.resolution; }
  /** @brief Cell of a world point (may be outside). */
  void cellOf(double x, double y, int* i, int* j) const;

  /** @brief map_server's format: `<base>.pgm` and `<base>.yaml` (occupied 0, free 254, unknown 205). */
  void save(const std::string& base) const;
  /** @brief Reads what save() wrote; throws std::runtime_error naming the file and the line. */
  static OccupancyGrid load(const std::string& yaml_file);

 private:
  void grow(int i, int j);  ///< makes cell (i, j) part of the grid
  void update(int i, int j, float delta);

  GridParams params_;
  float hit_, miss_;
  int width_ = 0, height_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0;  ///< world position of cell (0, 0)'s corner
  std::vector<float> log_odds_;
  std::vector<uint8_t> known_;
};

}  // namespace rugbot_mapping
