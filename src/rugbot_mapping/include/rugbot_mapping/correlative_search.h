// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rugbot_mapping/occupancy_grid.h"

namespace rugbot_mapping {

/** @brief The best place a correlative search found, and how good it is. */
struct CorrelativeMatch {
  Pose2D pose;         ///< of the scan's frame in the grid's
  int score = -1;      ///< hits on occupied cells there
  double share = 0.0;  ///< score over the scan's hits
  bool found() const { return score > 0; }
};

/**
 * Where a scan's hits land on most of a grid's occupied cells (log-odds > 0), over every offset
 * within +-window of a guess at the grid's cell size and every 0.02 rad in +-angle_window; ties go
 * to the offset nearest the guess (along a corridor every offset scores the same), then to the
 * first heading and offset in order. A hit outside the grid at the guess never scores.
 *
 * branchAndBound() gives exactly what exhaustive() gives, by branch and bound (Olson, "Real-time
 * correlative scan matching", 2009; Cartographer's fast correlative matcher): a max-pooled
 * pyramid of the occupied cells bounds a block of 2^d x 2^d offsets with one look-up per hit,
 * and a block whose bound cannot beat the best leaf so far is never opened. A loop's 2.5 m window
 * is 51 x 51 offsets per heading; exhaustively every one of them reads every hit. The pyramid is
 * built per search over what the scan can reach (the grid changes with every keyframe), which
 * for a small window, or a scan of few hits over a wide area, costs more than trying every
 * offset: search() picks the cheaper by an estimate of both.
 */
class CorrelativeSearch {
 public:
  /** @brief Searches of `grid` (kept by reference) up to `window` [m] around a guess. */
  CorrelativeSearch(const OccupancyGrid& grid, double window);

  /** @brief By branchAndBound() or exhaustive(), whichever this window and scan make cheaper. */
  CorrelativeMatch search(const ScanPoints& scan, const Pose2D& guess, double angle_window) const;
  CorrelativeMatch branchAndBound(const ScanPoints& scan, const Pose2D& guess, double angle_window) const;
  /** @brief The same result by trying every offset and heading: the reference for tests and the bench. */
  CorrelativeMatch exhaustive(const ScanPoints& scan, const Pose2D& guess, double angle_window) const;

 private:
  /** A heading tried: its angle and the hits' cells (i, j) in the grid at the guess. */
  struct Heading {
    double theta;
    std::vector<int> i, j;
  };
  /**
   * The occupied cells where the headings' hits can land, as max-pooled levels: level d's cell
   * holds the max over [c, c + 2^d) in x and y. Only this window of the grid is copied, so a
   * search costs what the scan reaches, not what the grid holds.
   */
  struct Pyramid {
    int x0 = 0, y0 = 0, width = 0, height = 0;
    std::vector<std::vector<uint8_t>> levels;
    std::vector<std::vector<int>> cells;  ///< per heading, the hits as indices into a level
    int score(int heading, int level, int dx, int dy) const;
  };
  /** The cells the headings' hits cover, and how many hits there are (all 0 when none is on the grid). */
  struct HitBounds {
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    std::size_t hits = 0;
  };
  std::vector<Heading> headings(const ScanPoints& scan, const Pose2D& guess, double angle_window) const;
  static HitBounds hitBounds(const std::vector<Heading>& headings);
  /** @brief How far above the hits a pyramid reaches: +steps_ and a top block's 2^top - 1 cells. */
  int pyramidReach() const;
  Pyramid pyramid(const std::vector<Heading>& headings, const HitBounds& bounds) const;
  CorrelativeMatch branchAndBound(const std::vector<Heading>& headings, const HitBounds& bounds, const Pose2D& guess,
                                  const ScanPoints& scan) const;

  const OccupancyGrid& grid_;
  int steps_;   ///< offsets from -steps_ to +steps_ cells in x and y
  int levels_;  ///< pyramid levels 0 .. levels_-1; the top one's block covers every offset
};

}  // namespace rugbot_mapping
