// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/search_coverage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rugbot_common/grid_line.h"

namespace rugbot_autonomy {

void SearchCoverageParams::validate() const {
  if (!(range > 0.0 && fov > 0.0 && fov < 2.0 * M_PI && footprint_radius >= 0.0 && victim_radius >= 0.0 &&
        occupied_threshold > 0 && occupied_threshold <= 100))
    throw std::invalid_argument("search: range > 0, fov in (0, 2 pi), footprint_radius and victim_radius >= 0, "
                                "occupied_threshold in (0, 100]");
}

SearchCoverage::SearchCoverage(const SearchCoverageParams& params) : params_(params) { params_.validate(); }

std::int64_t SearchCoverage::key(const GridMap& grid, int i, int j) const {
  double x, y;
  grid.centreOf(i, j, &x, &y);
  const std::int64_t kx = static_cast<std::int64_t>(std::floor(x / grid.resolution));
  const std::int64_t ky = static_cast<std::int64_t>(std::floor(y / grid.resolution));
  // Shifted as unsigned: a negative cell index shifted left is undefined before C++20 (UBSan).
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(kx) << 32) ^
                                   (static_cast<std::uint64_t>(ky) & 0xffffffffu));
}

void SearchCoverage::look(const GridMap& grid, const Pose2D& view) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution > 0.0)) return;
  if (grid.resolution != resolution_) seen_.clear(), resolution_ = grid.resolution;
  int i0, j0;
  grid.cellOf(view.x, view.y, &i0, &j0);
  if (!grid.contains(i0, j0)) return;
  auto open = [&](int i, int j) {
    const int8_t c = grid.at(i, j);
    return c >= 0 && c < params_.occupied_threshold;
  };
  // The robot's own place: it stands there, so nothing lies there unseen.
  const int r = static_cast<int>(std::ceil(params_.footprint_radius / grid.resolution));
  for (int j = j0 - r; j <= j0 + r; ++j)
    for (int i = i0 - r; i <= i0 + r; ++i) {
      if (!grid.contains(i, j)) continue;
      double x, y;
      grid.centreOf(i, j, &x, &y);
      if (std::hypot(x - view.x, y - view.y) <= params_.footprint_radius && open(i, j)) seen_.insert(key(grid, i, j));
    }
  // Rays no more than half a cell apart at full range.
  const int rays = std::max(2, static_cast<int>(std::ceil(params_.fov * params_.range / (0.5 * grid.resolution))) + 1);
  for (int k = 0; k < rays; ++k) {
    const double a = view.yaw - 0.5 * params_.fov + params_.fov * k / (rays - 1);
    int i1, j1;
    grid.cellOf(view.x + params_.range * std::cos(a), view.y + params_.range * std::sin(a), &i1, &j1);
    rugbot_common::forEachCellOnLine(i0, j0, i1, j1, [&](int i, int j) {
      if (!grid.contains(i, j) || !open(i, j)) return false;
      seen_.insert(key(grid, i, j));
      return true;
    });
  }
}

bool SearchCoverage::searched(const GridMap& grid, double x, double y) const {
  int i, j;
  grid.cellOf(x, y, &i, &j);
  return grid.resolution == resolution_ && seen_.count(key(grid, i, j)) > 0;
}

GridMap SearchCoverage::mask(const GridMap& grid, const GridMap& known) const {
  if (known.width != grid.width || known.height != grid.height || known.cells.size() != grid.cells.size())
    throw std::invalid_argument("search: the known map is not in the grid's cells");
  GridMap out = known;
  const bool same = grid.resolution == resolution_;
  // Not through walls: a victim behind one is not seen by the part of it on this side.
  const std::vector<float> to_seen = chamferDistance(
      grid,
      [&](std::size_t k) {
        return same && seen_.count(key(grid, static_cast<int>(k) % grid.width, static_cast<int>(k) / grid.width)) > 0;
      },
      [&](std::size_t k) { return grid.cells[k] >= params_.occupied_threshold; });
  const float reach = static_cast<float>(params_.victim_radius / grid.resolution) + 1e-3f;
  for (std::size_t k = 0; k < grid.cells.size(); ++k) {
    const int8_t c = grid.cells[k];
    if (c >= 0 && c < params_.occupied_threshold && !(to_seen[k] <= reach)) out.cells[k] = -1;
  }
  return out;
}

}  // namespace rugbot_autonomy
