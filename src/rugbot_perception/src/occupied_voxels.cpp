// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/occupied_voxels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rugbot_perception {

int OccupiedVoxels::chunkShift(int voxels) {
  if (voxels < 1 || (voxels & (voxels - 1)) || voxels > 1024) throw std::invalid_argument("chunk_voxels must be a power of two, 1..1024");
  int s = 0;
  while ((1 << s) < voxels) ++s;
  return s;
}

std::vector<OccupiedVoxels::Chunk> OccupiedVoxels::update(const octomap::OcTree& tree,
                                                          const std::vector<octomap::OcTreeKey>& touched) {
  std::vector<Chunk> changed;
  for (const octomap::OcTreeKey& k : touched) {
    const octomap::OcTreeNode* n = tree.search(k);
    const bool occupied = n && tree.isNodeOccupied(n);
    const Chunk c = chunkOf(k);
    bool differs;
    if (occupied) {
      differs = chunks_[c].insert(pack(k)).second;
      count_ += differs;
    } else {
      auto it = chunks_.find(c);
      differs = it != chunks_.end() && it->second.erase(pack(k)) > 0;
      count_ -= differs;
      if (differs && it->second.empty()) chunks_.erase(it);
    }
    if (differs) changed.push_back(c);
  }
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  return changed;
}

std::vector<octomap::OcTreeKey> OccupiedVoxels::keys(Chunk chunk) const {
  std::vector<octomap::OcTreeKey> out;
  auto it = chunks_.find(chunk);
  if (it == chunks_.end()) return out;
  out.reserve(it->second.size());
  for (uint64_t p : it->second)
    out.emplace_back(static_cast<octomap::key_type>(p), static_cast<octomap::key_type>(p >> 16),
                     static_cast<octomap::key_type>(p >> 32));
  return out;
}

std::vector<OccupiedVoxels::Chunk> OccupiedVoxels::chunks() const {
  std::vector<Chunk> out;
  out.reserve(chunks_.size());
  for (const auto& c : chunks_) out.push_back(c.first);
  std::sort(out.begin(), out.end());
  return out;
}

int32_t OccupiedVoxels::markerId(Chunk c) {
  const auto part = [c](int i) { return static_cast<int32_t>((c >> (16 * i)) & 0x3FF); };
  return part(0) | part(1) << 10 | part(2) << 20;
}

OccupiedVoxels::Projection OccupiedVoxels::project(const octomap::OcTree& tree, double floor_z, double obstacle_min_z,
                                                   double obstacle_max_z, double drop_z) const {
  Projection p;
  p.resolution = tree.getResolution();
  int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()}, hi[2] = {-1, -1};
  for (const auto& c : chunks_)
    for (uint64_t k : c.second)
      for (int i = 0; i < 2; ++i) {
        const int v = static_cast<int>((k >> (16 * i)) & 0xFFFF);
        lo[i] = std::min(lo[i], v);
        hi[i] = std::max(hi[i], v);
      }
  if (hi[0] < 0) return p;
  p.width = hi[0] - lo[0] + 1;
  p.height = hi[1] - lo[1] + 1;
  p.origin_x = tree.keyToCoord(static_cast<octomap::key_type>(lo[0])) - 0.5 * p.resolution;
  p.origin_y = tree.keyToCoord(static_cast<octomap::key_type>(lo[1])) - 0.5 * p.resolution;
  p.cells.assign(static_cast<std::size_t>(p.width) * p.height, -1);
  for (const auto& c : chunks_)
    for (uint64_t k : c.second) {
      const double z = tree.keyToCoord(static_cast<octomap::key_type>(k >> 32));
      int8_t& cell = p.cells[static_cast<std::size_t>(((k >> 16) & 0xFFFF) - lo[1]) * p.width + ((k & 0xFFFF) - lo[0])];
      if ((z >= obstacle_min_z && z <= obstacle_max_z) || z < -drop_z)
        cell = 100;
      else if (std::abs(z) <= floor_z && cell < 0)
        cell = 0;
    }
  return p;
}

}  // namespace rugbot_perception
