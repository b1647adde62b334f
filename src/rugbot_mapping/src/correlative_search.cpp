// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/correlative_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

namespace rugbot_mapping {

namespace {

constexpr double kAngleStep = 0.02;  // [rad]
constexpr int kMinBranchSteps = 10;  // offsets either way below which search() tries them all
// A pyramid cell (its copy, four reads a level) against one hit at one offset: set by builds
// alternated on the hospital and FR079 logs (a speed choice only: both searches give one answer).
constexpr double kBlockCost = 8.0;

/** The smallest d*d over the integers in [lo, hi]. */
int nearestSquare(int lo, int hi) { return lo <= 0 && hi >= 0 ? 0 : std::min(lo * lo, hi * hi); }

}  // namespace

CorrelativeSearch::CorrelativeSearch(const OccupancyGrid& grid, double window)
    : grid_(grid), steps_(std::max(0, static_cast<int>(window / grid.resolution()))) {
  levels_ = 1;
  while ((1 << (levels_ - 1)) < 2 * steps_ + 1) ++levels_;
}

std::vector<CorrelativeSearch::Heading> CorrelativeSearch::headings(const ScanPoints& scan, const Pose2D& guess,
                                                                    double angle_window) const {
  std::vector<Heading> out;
  for (double da = -angle_window; da <= angle_window + 1e-9; da += kAngleStep) {
    Heading h{guess.theta + da, {}, {}};
    const double c = std::cos(h.theta), s = std::sin(h.theta);
    for (std::size_t k = 0; k < scan.x.size(); ++k) {
      if (!scan.hit[k]) continue;
      int i, j;
      grid_.cellOf(guess.x + c * scan.x[k] - s * scan.y[k], guess.y + s * scan.x[k] + c * scan.y[k], &i, &j);
      if (i < 0 || j < 0 || i >= grid_.width() || j >= grid_.height()) continue;  // outside: never occupied
      h.i.push_back(i);
      h.j.push_back(j);
    }
    out.push_back(std::move(h));
  }
  return out;
}

CorrelativeSearch::HitBounds CorrelativeSearch::hitBounds(const std::vector<Heading>& headings) {
  HitBounds b;
  int i0 = std::numeric_limits<int>::max(), i1 = -1, j0 = std::numeric_limits<int>::max(), j1 = -1;
  for (const Heading& h : headings) {
    b.hits += h.i.size();
    for (std::size_t k = 0; k < h.i.size(); ++k) {
      i0 = std::min(i0, h.i[k]), i1 = std::max(i1, h.i[k]);
      j0 = std::min(j0, h.j[k]), j1 = std::max(j1, h.j[k]);
    }
  }
  if (i1 >= 0) b = HitBounds{i0, i1, j0, j1, b.hits};  // else no hit on the grid: nothing ever scores
  return b;
}

int CorrelativeSearch::pyramidReach() const { return steps_ + (1 << (levels_ - 1)); }

CorrelativeSearch::Pyramid CorrelativeSearch::pyramid(const std::vector<Heading>& headings, const HitBounds& b) const {
  Pyramid p;
  // Offsets reach steps_ below the hits, and a top block's max 2^top - 1 beyond +steps_ above them.
  p.x0 = b.i0 - steps_;
  p.y0 = b.j0 - steps_;
  p.width = b.i1 + pyramidReach() - p.x0 + 1;
  p.height = b.j1 + pyramidReach() - p.y0 + 1;
  p.levels.resize(levels_);
  std::vector<uint8_t>& occupied = p.levels[0];
  occupied.assign(static_cast<std::size_t>(p.width) * p.height, 0);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      occupied[static_cast<std::size_t>(y) * p.width + x] = grid_.logOdds(x + p.x0, y + p.y0) > 0.0f;  // 0 outside
  // Level d from level d-1: the max of four blocks of half the size; beyond the far edge is free.
  for (int d = 1; d < levels_; ++d) {
    const int half = 1 << (d - 1);
    const std::vector<uint8_t>& below = p.levels[d - 1];
    std::vector<uint8_t>& level = p.levels[d];
    level.assign(below.size(), 0);
    for (int y = 0; y < p.height; ++y) {
      const uint8_t* row = &below[static_cast<std::size_t>(y) * p.width];
      const uint8_t* up = y + half < p.height ? row + static_cast<std::size_t>(half) * p.width : nullptr;
      uint8_t* out = &level[static_cast<std::size_t>(y) * p.width];
      for (int x = 0; x < p.width; ++x) {
        uint8_t m = row[x];
        if (x + half < p.width) m |= row[x + half];
        if (up) {
          m |= up[x];
          if (x + half < p.width) m |= up[x + half];
        }
        out[x] = m;
      }
    }
  }
  p.cells.resize(headings.size());
  for (std::size_t h = 0; h < headings.size(); ++h) {
    p.cells[h].reserve(headings[h].i.size());
    for (std::size_t k = 0; k < headings[h].i.size(); ++k)
      p.cells[h].push_back((headings[h].j[k] - p.y0) * p.width + headings[h].i[k] - p.x0);
  }
  return p;
}

int CorrelativeSearch::Pyramid::score(int heading, int level, int dx, int dy) const {
  const uint8_t* at = levels[level].data() + dy * width + dx;
  int sum = 0;
  for (int c : cells[heading]) sum += at[c];
  return sum;
}

namespace {

/** What the exhaustive loop keeps: the best score, then the nearest offset, then the first in order. */
struct Best {
  int score = -1, spread = 0, heading = 0, dy = 0, dx = 0;
  bool beatenBy(int s, int sp, int h, int y, int x) const {
    if (s != score) return s > score;
    if (sp != spread) return sp < spread;
    return std::tie(h, y, x) < std::tie(heading, dy, dx);
  }
};

CorrelativeMatch toMatch(const Best& best, const Pose2D& guess, double theta, double resolution, const ScanPoints& scan) {
  CorrelativeMatch m;
  m.score = best.score;
  m.pose = Pose2D{guess.x + best.dx * resolution, guess.y + best.dy * resolution, theta};
  const auto hits = std::count(scan.hit.begin(), scan.hit.end(), true);
  m.share = hits && best.score > 0 ? best.score / static_cast<double>(hits) : 0.0;
  return m;
}

}  // namespace

CorrelativeMatch CorrelativeSearch::exhaustive(const ScanPoints& scan, const Pose2D& guess, double angle_window) const {
  // The occupied cells copied once into a byte grid with a margin of the window, so the inner
  // loop is one load per hit and offset.
  const int w = grid_.width() + 2 * steps_, h = grid_.height() + 2 * steps_;
  std::vector<uint8_t> occupied(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < grid_.height(); ++j)
    for (int i = 0; i < grid_.width(); ++i)
      occupied[static_cast<std::size_t>(j + steps_) * w + i + steps_] = grid_.logOdds(i, j) > 0.0f;
  const std::vector<Heading> hs = headings(scan, guess, angle_window);
  Best best;
  std::vector<int> cells;
  for (int heading = 0; heading < static_cast<int>(hs.size()); ++heading) {
    const Heading& hd = hs[heading];
    cells.clear();
    for (std::size_t k = 0; k < hd.i.size(); ++k) cells.push_back((hd.j[k] + steps_) * w + hd.i[k] + steps_);
    for (int dy = -steps_; dy <= steps_; ++dy)
      for (int dx = -steps_; dx <= steps_; ++dx) {
        const int offset = dy * w + dx;
        int score = 0;
        for (int cell : cells) score += occupied[cell + offset];
        if (best.beatenBy(score, dx * dx + dy * dy, heading, dy, dx)) best = Best{score, dx * dx + dy * dy, heading, dy, dx};
      }
  }
  if (hs.empty()) return {};
  return toMatch(best, guess, hs[best.heading].theta, grid_.resolution(), scan);
}

CorrelativeMatch CorrelativeSearch::search(const ScanPoints& scan, const Pose2D& guess, double angle_window) const {
  // The pyramid is a pass over the scan's reach per level, and the blocks are opened one hit
  // list at a time; trying every offset is one byte add per hit and offset. Under 10 cells
  // either way (the front end's 0.3 m recovery, a loop right after a closure) that is as fast
  // (correlative_search_bench: 1.0x at 0.3 m, 1.6x at 0.6 m at 0.1 m cells), and a scan of few
  // hits over a wide area (the hospital's) is cheaper tried out: by this estimate of both costs.
  if (steps_ < kMinBranchSteps) return exhaustive(scan, guess, angle_window);
  const std::vector<Heading> hs = headings(scan, guess, angle_window);
  const HitBounds b = hitBounds(hs);
  // The pyramid's cells (as pyramid() lays them out) against every hit at every offset.
  const double area = (b.i1 - b.i0 + 1.0 + steps_ + pyramidReach()) * (b.j1 - b.j0 + 1.0 + steps_ + pyramidReach());
  const double offsets = (2.0 * steps_ + 1) * (2.0 * steps_ + 1);
  if (static_cast<double>(b.hits) * offsets < kBlockCost * levels_ * area) return exhaustive(scan, guess, angle_window);
  return branchAndBound(hs, b, guess, scan);
}

CorrelativeMatch CorrelativeSearch::branchAndBound(const ScanPoints& scan, const Pose2D& guess,
                                                   double angle_window) const {
  const std::vector<Heading> hs = headings(scan, guess, angle_window);
  return branchAndBound(hs, hitBounds(hs), guess, scan);
}

CorrelativeMatch CorrelativeSearch::branchAndBound(const std::vector<Heading>& hs, const HitBounds& bounds,
                                                   const Pose2D& guess, const ScanPoints& scan) const {
  if (hs.empty()) return {};
  const Pyramid p = pyramid(hs, bounds);
  // A block: offsets [dx, dx + 2^level) x [dy, dy + 2^level), clipped to +-steps_; bound >= every score in it.
  struct Block {
    int heading, level, dx, dy, bound;
  };
  Best best;
  auto spreadOf = [&](const Block& b) {
    const int last = (1 << b.level) - 1;
    return nearestSquare(b.dx, std::min(b.dx + last, steps_)) + nearestSquare(b.dy, std::min(b.dy + last, steps_));
  };
  // Highest bound first; among equal bounds the block nearest the guess, so that along a
  // corridor, where every offset ties, the winning leaf comes early and prunes the rest.
  auto byBound = [&](const Block& a, const Block& b) {
    return a.bound != b.bound ? a.bound > b.bound : spreadOf(a) < spreadOf(b);
  };
  std::function<void(const Block&)> descend = [&](const Block& b) {
    // The bound (exact at a leaf) and the block's nearest offset against the best leaf so far.
    if (b.bound < best.score || (b.bound == best.score && spreadOf(b) > best.spread)) return;
    if (b.level == 0) {
      if (best.beatenBy(b.bound, b.dx * b.dx + b.dy * b.dy, b.heading, b.dy, b.dx))
        best = Best{b.bound, b.dx * b.dx + b.dy * b.dy, b.heading, b.dy, b.dx};
      return;
    }
    const int half = 1 << (b.level - 1);
    Block kids[4];
    int n = 0;
    for (int qy = 0; qy < 2; ++qy)
      for (int qx = 0; qx < 2; ++qx) {
        const int dx = b.dx + qx * half, dy = b.dy + qy * half;
        if (dx > steps_ || dy > steps_) continue;
        kids[n++] = Block{b.heading, b.level - 1, dx, dy, p.score(b.heading, b.level - 1, dx, dy)};
      }
    std::stable_sort(kids, kids + n, byBound);
    for (int k = 0; k < n; ++k) descend(kids[k]);
  };
  std::vector<Block> roots;
  const int top = levels_ - 1;
  for (int h = 0; h < static_cast<int>(hs.size()); ++h)
    roots.push_back(Block{h, top, -steps_, -steps_, p.score(h, top, -steps_, -steps_)});
  std::stable_sort(roots.begin(), roots.end(), byBound);
  for (const Block& r : roots) descend(r);
  return toMatch(best, guess, hs[best.heading].theta, grid_.resolution(), scan);
}

}  // namespace rugbot_mapping
