// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <octomap/OcTree.h>

namespace rugbot_perception {

/**
 * The occupied voxels of an OcTree, kept up to date from what each insert touched and grouped in
 * cubic chunks, so that a viewer can be sent only the chunks that changed: publishing then costs
 * what changed, not the map's size. Also the map's 2D projection for a planner.
 */
class OccupiedVoxels {
 public:
  using Chunk = uint64_t;  ///< packed chunk coordinates
  explicit OccupiedVoxels(int chunk_voxels = 16) : shift_(chunkShift(chunk_voxels)) {}

  /** @brief Re-reads the touched voxels' states; returns the chunks whose occupied set changed. */
  std::vector<Chunk> update(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& touched);
  void clear() { chunks_.clear(); count_ = 0; }

  /** @brief The occupied voxels of a chunk (empty when none). */
  std::vector<octomap::OcTreeKey> keys(Chunk chunk) const;
  /** @brief Every chunk that holds an occupied voxel. */
  std::vector<Chunk> chunks() const;
  std::size_t size() const { return count_; }
  /** @brief A small id for a chunk (its coordinates, 10 bits each), stable for the map's life. */
  static int32_t markerId(Chunk c);

  /** @brief Cell states of a 2D projection: -1 unknown, 0 free floor, 100 blocked. */
  struct Projection {
    int width = 0, height = 0;
    double origin_x = 0.0, origin_y = 0.0, resolution = 0.0;
    std::vector<int8_t> cells;  ///< row-major from (origin_x, origin_y)
  };
  /**
   * @brief Projects the occupied voxels: a column is blocked by a voxel between `obstacle_min_z`
   * and `obstacle_max_z` (what the robot would hit, including what the front laser, at its
   * height, cannot see) or one below `-drop_z` (a drop-off); free where only floor voxels
   * (within +-`floor_z`) lie; above `obstacle_max_z` (overhangs the robot passes under)
   * does not count.
   */
  Projection project(const octomap::OcTree& tree, double floor_z, double obstacle_min_z, double obstacle_max_z,
                     double drop_z) const;

 private:
  static int chunkShift(int voxels);
  Chunk chunkOf(const octomap::OcTreeKey& k) const {
    return static_cast<Chunk>(k[0] >> shift_) | static_cast<Chunk>(k[1] >> shift_) << 16 |
           static_cast<Chunk>(k[2] >> shift_) << 32;
  }
  static uint64_t pack(const octomap::OcTreeKey& k) {
    return static_cast<uint64_t>(k[0]) | static_cast<uint64_t>(k[1]) << 16 | static_cast<uint64_t>(k[2]) << 32;
  }
  int shift_;
  std::unordered_map<Chunk, std::unordered_set<uint64_t>> chunks_;
  std::size_t count_ = 0;
};

}  // namespace rugbot_perception
