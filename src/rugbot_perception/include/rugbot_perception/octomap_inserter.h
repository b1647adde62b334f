// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <octomap/OcTree.h>

namespace rugbot_perception {

/**
 * Inserts depth clouds into an octomap::OcTree several times faster than
 * OcTree::insertPointCloud (what octomap_server calls), with the same rules: every voxel a
 * cloud touches is updated once, occupied wins over free, rays longer than `max_range` mark
 * only free space up to it. Where the stock call keeps two hash sets of keys and walks the
 * tree from the root for each update, this
 *  - casts one ray per occupied endpoint voxel (from the first point in it), with octomap's own
 *    Amanatides-Woo stepping, so a ray visits the voxels stock would;
 *  - removes duplicates in a dense byte grid over the cloud's bounding box instead of hash sets;
 *  - updates the voxels in Morton (depth-first) order, descending only from where consecutive
 *    voxels' paths part instead of from the root (twice) for each, and refreshes each inner node
 *    above them once, when the pass leaves it, instead of on every update (or the whole tree,
 *    as updateInnerOccupancy() would).
 * One ray per voxel is the one difference of substance: rays to the same endpoint voxel differ
 * only near its walls; `bench/octomap_bench` and the gtests measure the agreement (>= 99 %).
 */
class OctomapInserter {
 public:
  OctomapInserter(octomap::OcTree* tree, double max_range);

  /** @brief A cloud in the tree's frame, measured from `origin`. */
  void insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin);

  /** @brief Keys updated by the last insert() (occupied first), for incremental publishing. */
  const std::vector<octomap::OcTreeKey>& touched() const { return touched_; }
  std::size_t lastOccupied() const { return occupied_count_; }

 private:
  /** Marks the voxels from `origin` to `end` free (not the end voxel), octomap's stepping. */
  void castFree(const octomap::point3d& origin, const octomap::point3d& end, const octomap::OcTreeKey& key_origin);
  /** The grid cell of a key, or -1 outside the grid. */
  int64_t cell(const octomap::OcTreeKey& k) const;
  /** Leaves and the inner nodes above them, in one depth-first pass over the touched voxels. */
  void updateTree();

  octomap::OcTree* tree_;
  double max_range_;
  // The dense grid over this cloud's box: 0 untouched, 1 free, 2 occupied.
  std::vector<uint8_t> grid_;
  int lo_[3] = {0, 0, 0}, size_[3] = {0, 0, 0};
  std::vector<octomap::OcTreeKey> touched_;
  std::vector<uint64_t> codes_, scratch_;  // Morton code << 1 | occupied, sorted
  std::size_t occupied_count_ = 0;
};

/** @brief Agreement of two trees' voxel states (free, occupied, unknown) over the volume either knows [0..1]. */
double voxelAgreement(const octomap::OcTree& a, const octomap::OcTree& b);

}  // namespace rugbot_perception
