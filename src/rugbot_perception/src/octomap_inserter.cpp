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
  // OcTreeBaseImpl::computeRayKeys, step for step (the same voxels in the same order), without
  // the KeyRay: the key is kept packed in one integer and the grid cell as a running index, so
  // a step is a few additions and one byte test.
  octomap::OcTreeKey key_end;
  if (!tree_->coordToKeyChecked(end, key_end) || key_origin == key_end) return;
  const auto pack = [](const octomap::OcTreeKey& k) {
    return static_cast<uint64_t>(k[0]) | static_cast<uint64_t>(k[1]) << 16 | static_cast<uint64_t>(k[2]) << 32;
  };
  const int64_t stride[3] = {1, size_[0], static_cast<int64_t>(size_[0]) * size_[1]};
  int64_t index = cell(key_origin);
  uint64_t current = pack(key_origin);
  const uint64_t last = pack(key_end);
  auto mark = [&] {
    uint8_t& g = grid_[index];
    if (g & (kFree | kOccupied)) return;
    g |= kFree;
    touched_.emplace_back(static_cast<octomap::key_type>(current), static_cast<octomap::key_type>(current >> 16),
                          static_cast<octomap::key_type>(current >> 32));
  };
  mark();
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  int step[3];
  int64_t index_step[3];
  uint64_t key_step[3];
  double t_max[3], t_delta[3];
  const double resolution = tree_->getResolution();
  for (int i = 0; i < 3; ++i) {
    step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    index_step[i] = step[i] * stride[i];
    key_step[i] = static_cast<uint64_t>(static_cast<int64_t>(step[i])) << (16 * i);  // wraps like a signed add
    if (step[i] != 0) {
      double border = tree_->keyToCoord(key_origin[i]);
      border += static_cast<float>(step[i] * resolution * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    } else {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  while (true) {
    const int dim = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    current += key_step[dim];
    index += index_step[dim];
    t_max[dim] += t_delta[dim];
    if (current == last) return;
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) return;
    mark();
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

  updateTree();
}

namespace {
/** The bits of a 16-bit value spread to every third of 48. */
uint64_t spread(uint64_t v) {
  v = (v | (v << 16)) & 0x0000FF0000FFull;
  v = (v | (v << 8)) & 0x00F00F00F00Full;
  v = (v | (v << 4)) & 0x0C30C30C30C3ull;
  v = (v | (v << 2)) & 0x249249249249ull;
  return v;
}
/** Morton code in octomap's child order (the x, y, z bits of a level make its child index). */
uint64_t morton(const octomap::OcTreeKey& k) { return spread(k[0]) | (spread(k[1]) << 1) | (spread(k[2]) << 2); }
octomap::OcTreeKey unmorton(uint64_t m) {
  auto compact = [](uint64_t v) {
    v &= 0x249249249249ull;
    v = (v ^ (v >> 2)) & 0x0C30C30C30C3ull;
    v = (v ^ (v >> 4)) & 0x00F00F00F00Full;
    v = (v ^ (v >> 8)) & 0x0000FF0000FFull;
    v = (v ^ (v >> 16)) & 0x00000000FFFFull;
    return static_cast<octomap::key_type>(v);
  };
  return octomap::OcTreeKey(compact(m), compact(m >> 1), compact(m >> 2));
}

/** LSD radix sort of 49-bit codes, 11 bits a pass: a third of std::sort's time at 30k codes. */
void radixSort(std::vector<uint64_t>* v, std::vector<uint64_t>* scratch) {
  constexpr int kBits = 11, kBuckets = 1 << kBits;
  scratch->resize(v->size());
  for (int shift = 0; shift < 49; shift += kBits) {
    std::size_t count[kBuckets + 1] = {0};
    for (uint64_t x : *v) ++count[((x >> shift) & (kBuckets - 1)) + 1];
    for (int i = 0; i < kBuckets; ++i) count[i + 1] += count[i];
    for (uint64_t x : *v) (*scratch)[count[(x >> shift) & (kBuckets - 1)]++] = x;
    v->swap(*scratch);
  }
}
}  // namespace

void OctomapInserter::updateTree() {
  // In Morton order the voxels come in the tree's own depth-first order: consecutive ones share
  // the path from the root down to where they part, so each descends only from there, and a
  // subtree, once left, is never entered again: its inner nodes are final and take their
  // children's occupancy as the pass leaves them. The stock updateNode walks from the root
  // twice per voxel (a search, then the update) and refreshes every inner node on the way.
  codes_.clear();
  for (std::size_t i = 0; i < touched_.size(); ++i)
    codes_.push_back(morton(touched_[i]) << 1 | static_cast<uint64_t>(i < occupied_count_));
  radixSort(&codes_, &scratch_);
  if (codes_.empty()) return;
  if (!tree_->getRoot()) tree_->updateNode(unmorton(codes_[0] >> 1), static_cast<bool>(codes_[0] & 1), /*lazy_eval=*/true);
  const float hit = tree_->getProbHitLog(), miss = tree_->getProbMissLog();
  octomap::OcTreeNode* path[kDepth + 1];
  path[0] = tree_->getRoot();
  uint64_t previous = 0;
  bool first = true;
  for (const uint64_t code : codes_) {
    const uint64_t m = code >> 1;
    int depth = 0;
    if (!first) {
      const uint64_t diff = m ^ previous;
      const int shared = diff ? kDepth - 1 - (63 - __builtin_clzll(diff)) / 3 : kDepth;
      for (int d = kDepth - 1; d > shared; --d) path[d]->updateOccupancyChildren();  // left for good
      depth = shared;
    }
    first = false;
    previous = m;
    const octomap::OcTreeKey key = unmorton(m);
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
    tree_->updateNodeLogOdds(node, (code & 1) ? hit : miss);
  }
  for (int d = kDepth - 1; d >= 0; --d) path[d]->updateOccupancyChildren();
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
