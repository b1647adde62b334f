// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace rugbot_autonomy {

/**
 * An occupancy grid as nav_msgs/OccupancyGrid carries it, axis-aligned: cells row-major from the
 * origin (the corner of cell (0, 0)), -1 unknown, 0..100 occupancy probability in percent.
 */
struct GridMap {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< [m]
  double origin_x = 0.0;     ///< [m]
  double origin_y = 0.0;
  std::vector<int8_t> cells;

  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  int index(int i, int j) const { return j * width + i; }
  int8_t at(int i, int j) const { return cells[static_cast<std::size_t>(index(i, j))]; }
  void cellOf(double x, double y, int* i, int* j) const {
    *i = static_cast<int>(std::floor((x - origin_x) / resolution));
    *j = static_cast<int>(std::floor((y - origin_y) / resolution));
  }
  void centreOf(int i, int j, double* x, double* y) const {
    *x = origin_x + (i + 0.5) * resolution;
    *y = origin_y + (j + 0.5) * resolution;
  }
};

/**
 * @brief Chamfer distance [cells] from every cell of `g` to the nearest cell k with `source(k)`
 * (two passes, steps 1 and sqrt 2), not through cells with `barrier(k)` (they stay infinite too);
 * infinity where there is none.
 */
template <typename Source, typename Barrier>
std::vector<float> chamferDistance(const GridMap& g, Source source, Barrier barrier) {
  const float inf = std::numeric_limits<float>::infinity(), d1 = 1.0f, d2 = static_cast<float>(M_SQRT2);
  std::vector<float> d(g.cells.size(), inf);
  for (std::size_t k = 0; k < g.cells.size(); ++k)
    if (source(k)) d[k] = 0.0f;
  auto relax = [&](int i, int j, int di, int dj, float w) {
    const std::size_t k = static_cast<std::size_t>(g.index(i, j));
    if (g.contains(i + di, j + dj) && !barrier(k))
      d[k] = std::min(d[k], d[static_cast<std::size_t>(g.index(i + di, j + dj))] + w);
  };
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      relax(i, j, -1, 0, d1), relax(i, j, 0, -1, d1), relax(i, j, -1, -1, d2), relax(i, j, 1, -1, d2);
    }
  for (int j = g.height - 1; j >= 0; --j)
    for (int i = g.width - 1; i >= 0; --i) {
      relax(i, j, 1, 0, d1), relax(i, j, 0, 1, d1), relax(i, j, 1, 1, d2), relax(i, j, -1, 1, d2);
    }
  return d;
}

/** @brief chamferDistance with nothing in the way. */
template <typename Source>
std::vector<float> chamferDistance(const GridMap& g, Source source) {
  return chamferDistance(g, source, [](std::size_t) { return false; });
}

/**
 * @brief Calls `visit(cells)` once for each 8-connected cluster of the cells (i, j) of `g` with
 * `member(i, j)`: the cells' indices, in the order a depth-first fill from the cluster's first
 * cell in row-major order reaches them.
 */
template <typename Member, typename Visit>
void forEachCluster(const GridMap& g, Member member, Visit visit) {
  static constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::vector<char> seen(g.cells.size(), 0);
  std::vector<int> stack, cluster;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const int k0 = g.index(i, j);
      if (seen[static_cast<std::size_t>(k0)] || !member(i, j)) continue;
      cluster.clear();
      stack.assign(1, k0);
      seen[static_cast<std::size_t>(k0)] = 1;
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        cluster.push_back(k);
        const int ci = k % g.width, cj = k / g.width;
        for (int m = 0; m < 8; ++m) {
          const int ni = ci + kDi[m], nj = cj + kDj[m];
          if (!g.contains(ni, nj)) continue;
          const std::size_t nk = static_cast<std::size_t>(g.index(ni, nj));
          if (!seen[nk] && member(ni, nj)) seen[nk] = 1, stack.push_back(static_cast<int>(nk));
        }
      }
      visit(static_cast<const std::vector<int>&>(cluster));
    }
}

/**
 * @brief Sets the cells of `grid` whose centres lie within `radius` [m] of (x, y), and the cell
 * holding (x, y), to `value`: an obstacle the map does not show (a victim below the lasers) for
 * a planner that plans on the map.
 */
inline void fillDisc(GridMap* grid, double x, double y, double radius, int8_t value) {
  int ci, cj;
  grid->cellOf(x, y, &ci, &cj);
  const int r = static_cast<int>(std::ceil(radius / grid->resolution));
  for (int j = cj - r; j <= cj + r; ++j)
    for (int i = ci - r; i <= ci + r; ++i) {
      if (!grid->contains(i, j)) continue;
      double cx, cy;
      grid->centreOf(i, j, &cx, &cy);
      if ((i == ci && j == cj) || std::hypot(cx - x, cy - y) <= radius)
        grid->cells[static_cast<std::size_t>(grid->index(i, j))] = value;
    }
}

/**
 * @brief Calls `visit(x, y)` with the centre of every cell of `grid` at or above `threshold` [%]
 * whose centre lies within `radius` [m] of (x, y): the walls near the robot.
 */
template <typename Visit>
void forEachOccupiedWithin(const GridMap& grid, double x, double y, double radius, int threshold, Visit visit) {
  int ci, cj;
  grid.cellOf(x, y, &ci, &cj);
  const int r = static_cast<int>(std::ceil(radius / grid.resolution));
  for (int j = std::max(0, cj - r); j <= std::min(grid.height - 1, cj + r); ++j)
    for (int i = std::max(0, ci - r); i <= std::min(grid.width - 1, ci + r); ++i) {
      if (grid.at(i, j) < threshold) continue;  // unknown (-1) too
      double cx, cy;
      grid.centreOf(i, j, &cx, &cy);
      if (std::hypot(cx - x, cy - y) <= radius) visit(cx, cy);
    }
}

}  // namespace rugbot_autonomy
