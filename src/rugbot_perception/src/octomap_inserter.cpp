// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/octomap_inserter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rugbot_perception {

namespace {
constexpr uint8_t kFree = 1, kOccupied = 2, kCast = 4;  // grid bits
constexpr int kDepth = 16;                              // octomap's tree depth
}  // namespace

OctomapInserter::OctomapInserter(octomap::OcTree* tree, double max_range) : tree_(tree), max_range_(max_range) {}

int64_t OctomapInserter::cell(const octomap::OcTreeKey& k) const {
  const int x = k[0] - lo_[0], y = k[1] - lo_[1], z = k[2] - lo_[2];
  if (x < 0 || y < 0 || z < 0 || x >= size_[0] || y >= size_[1] || z >= size_[2]) return -1;
  return (static_cast<int64_t>(z) * size_[1] + y) * size_[0] + x;
}

void OctomapInserter::castFree(const octomap::point3d& origin, const octomap::point3d& end,
                               const octomap::OcTreeKey& key_origin) {
  // OcTreeBaseImpl::computeRayKeys, step for step, without the KeyRay: the same voxels in the
  // same order, each marked in the grid as it is met.
  octomap::OcTreeKey key_end;
  if (!tree_->coordToKeyChecked(end, key_end) || key_origin == key_end) return;
  auto mark = [this](const octomap::OcTreeKey& k) {
    const int64_t c = cell(k);
    if (c < 0 || (grid_[c] & (kFree | kOccupied))) return;
    grid_[c] |= kFree;
    touched_.push_back(k);
  };
  mark(key_origin);
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  int step[3];
  double t_max[3], t_delta[3];
  octomap::OcTreeKey current = key_origin;
  const double resolution = tree_->getResolution();
  for (int i = 0; i < 3; ++i) {
    step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    if (step[i] != 0) {
      double border = tree_->keyToCoord(current[i]);
      border += static_cast<float>(step[i] * resolution * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    } else {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  while (true) {
    const int dim = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    current[dim] += step[dim];
    t_max[dim] += t_delta[dim];
    if (current == key_end) return;
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) return;
    mark(current);
  }
}

void OctomapInserter::insert(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin_in) {
  touched_.clear();
  occupied_count_ = 0;
  const octomap::point3d origin(origin_in.x(), origin_in.y(), origin_in.z());
  octomap::OcTreeKey key_origin;
  if (!tree_->coordToKeyChecked(origin, key_origin)) return;

  // Endpoints (clipped at max_range) and the box in key space that holds every ray.
  struct Ray {
    octomap::point3d end;
    octomap::OcTreeKey key;
    bool occupied;
  };
  std::vector<Ray> rays;
  rays.reserve(points.size());
  int lo[3] = {key_origin[0], key_origin[1], key_origin[2]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const octomap::point3d q(p.x(), p.y(), p.z());
    const double range = (q - origin).norm();
    Ray r;
    r.occupied = max_range_ < 0.0 || range <= max_range_;
    r.end = r.occupied ? q : origin + (q - origin).normalized() * static_cast<float>(max_range_);
    if (!tree_->coordToKeyChecked(r.end, r.key)) continue;
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min<int>(lo[i], r.key[i]);
      hi[i] = std::max<int>(hi[i], r.key[i]);
    }
    rays.push_back(r);
  }
  for (int i = 0; i < 3; ++i) {
    lo_[i] = lo[i];
    size_[i] = hi[i] - lo[i] + 1;
  }
  grid_.assign(static_cast<std::size_t>(size_[0]) * size_[1] * size_[2], 0);

  // Occupied endpoints first (they win over free space), one ray per endpoint voxel.
  std::vector<char> cast(rays.size(), 0);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    uint8_t& g = grid_[cell(r.key)];
    if (g & kCast) continue;  // a ray to this voxel is cast already
    g |= kCast;
    cast[i] = 1;
    if (r.occupied) {
      g |= kOccupied;
      touched_.push_back(r.key);
    }
  }
  occupied_count_ = touched_.size();
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (cast[i]) castFree(origin, rays[i].end, key_origin);

  updateLeaves();
  updateInnerNodes();
}

void OctomapInserter::updateLeaves() {
  // In the grid's order (x fastest), consecutive voxels share all but the last levels of their
  // path from the root: keep the path and descend only from where two keys part. The stock
  // updateNode walks from the root twice per voxel (a search, then the update).
  octomap::OcTreeNode* path[kDepth + 1];
  int valid = -1;  // path[0..valid] belongs to `previous`
  octomap::OcTreeKey previous;
  const float hit = tree_->getProbHitLog(), miss = tree_->getProbMissLog();
  const std::size_t cells = grid_.size();
  for (std::size_t c = 0; c < cells; ++c) {
    const uint8_t g = grid_[c];
    if (!(g & (kFree | kOccupied))) continue;
    const int x = static_cast<int>(c % size_[0]), y = static_cast<int>((c / size_[0]) % size_[1]),
              z = static_cast<int>(c / (static_cast<std::size_t>(size_[0]) * size_[1]));
    const octomap::OcTreeKey key(lo_[0] + x, lo_[1] + y, lo_[2] + z);
    const bool occupied = g & kOccupied;
    if (!tree_->getRoot()) {  // an empty tree: the stock call makes the root
      tree_->updateNode(key, occupied, /*lazy_eval=*/true);
      continue;
    }
    int depth = 0;
    if (valid >= 0) {
      // Levels shared with the previous key: the leading bits all three coordinates agree on.
      const unsigned diff = (key[0] ^ previous[0]) | (key[1] ^ previous[1]) | (key[2] ^ previous[2]);
      const int shared = diff ? kDepth - (32 - __builtin_clz(diff)) : kDepth;
      depth = std::min(valid, shared);
    }
    path[0] = tree_->getRoot();
    octomap::OcTreeNode* node = path[depth];
    bool created = false;  // `node` was made just now, on this descent
    for (; depth < kDepth; ++depth) {
      const unsigned pos = octomap::computeChildIdx(key, kDepth - 1 - depth);
      if (!tree_->nodeChildExists(node, pos)) {
        // An inner node without children that was not made on this descent is a pruned leaf:
        // it stands for its eight children, which must exist before one changes.
        if (!created && !tree_->nodeHasChildren(node)) {
          tree_->expandNode(node);
        } else {
          tree_->createNodeChild(node, pos);
          created = true;
        }
      }
      node = tree_->getNodeChild(node, pos);
      path[depth + 1] = node;
    }
    valid = kDepth;
    previous = key;
    tree_->updateNodeLogOdds(node, occupied ? hit : miss);
  }
}

void OctomapInserter::updateInnerNodes() {
  // Level by level up the tree, each changed node's parent once: a dense grid at the level
  // removes the duplicates, as for the leaves.
  std::vector<octomap::OcTreeKey> level = touched_, parents;
  std::vector<uint8_t> seen;
  for (int up = 1; up <= kDepth && !level.empty(); ++up) {
    int lo[3], size[3];
    for (int i = 0; i < 3; ++i) {
      lo[i] = lo_[i] >> up;
      size[i] = ((lo_[i] + size_[i] - 1) >> up) - lo[i] + 1;
    }
    seen.assign(static_cast<std::size_t>(size[0]) * size[1] * size[2], 0);
    parents.clear();
    for (const octomap::OcTreeKey& k : level) {
      const std::size_t c = (static_cast<std::size_t>((k[2] >> up) - lo[2]) * size[1] + ((k[1] >> up) - lo[1])) * size[0] +
                            ((k[0] >> up) - lo[0]);
      if (seen[c]) continue;
      seen[c] = 1;
      parents.push_back(k);  // any key below the parent finds it
      if (octomap::OcTreeNode* n = tree_->search(k, static_cast<unsigned>(kDepth - up))) n->updateOccupancyChildren();
    }
    level.swap(parents);
  }
}

double voxelAgreement(const octomap::OcTree& a, const octomap::OcTree& b) {
  // Volumes in units of the finest voxel. Leaves of either tree are visited at their own size
  // (pruned leaves are big), and each is looked up in the other at that size's centre.
  double same = 0.0, total = 0.0;
  auto compare = [&](const octomap::OcTree& x, const octomap::OcTree& y, bool count_both) {
    for (auto it = x.begin_leafs(), end = x.end_leafs(); it != end; ++it) {
      const double volume = std::pow(2.0, 3.0 * (kDepth - static_cast<int>(it.getDepth())));
      const octomap::OcTreeNode* other = y.search(it.getKey(), it.getDepth());
      if (!other) {
        total += volume;  // known in x, unknown in y
        continue;
      }
      if (!count_both) continue;  // both known: counted from the other side
      total += volume;
      if (x.isNodeOccupied(*it) == y.isNodeOccupied(other)) same += volume;
    }
  };
  compare(a, b, true);
  compare(b, a, false);
  return total > 0.0 ? same / total : 1.0;
}

}  // namespace rugbot_perception
