// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rugbot_victims/victim_tracker.h"

namespace rugbot_victims {

/** @brief One victim of the merged list: where the robots that saw it put it. */
struct MergedVictim {
  std::uint32_t id = 0;                     ///< 1, 2, 3 ... stable
  VictimState state = VictimState::kPending;  ///< confirmed if any robot's operator confirmed it
  double x = 0.0, y = 0.0, z = 0.0;          ///< mean of its reports, in the common frame [m]
  std::vector<std::size_t> robots;           ///< which robots reported it (their indices)
  Victim best;                               ///< the report with the most detections (evidence, images)
};

/**
 * Merges the victim lists of several robots, each already in one common frame, into one list in
 * which a victim seen by two robots is one victim (the paper's point of autonomy: one operator
 * for many robots). Each robot's victim keeps the merged victim it first joined, so merged ids
 * are as stable as the trackers' own; a robot's new victim joins the nearest merged victim within
 * merge_distance, whoever reported it (a robot's own map drifts, and one victim seen again from
 * elsewhere can become two of its tracker's), else starts a new one. A robot whose list loses an id
 * has restarted its tracker: its ids are new from then on.
 */
class VictimMerger {
 public:
  explicit VictimMerger(std::size_t robots, const TrackerParams& params = TrackerParams{});

  /** @brief Replaces robot `robot`'s list (its tracker's whole output, in the common frame). */
  void update(std::size_t robot, const std::vector<Victim>& victims);

  const std::vector<MergedVictim>& victims() const { return merged_; }

  /** @brief A robot's own victim: the robot's index and the id in its list. */
  struct Report {
    std::size_t robot = 0;
    std::uint32_t id = 0;
  };
  /**
   * @brief The robots' victims behind merged victim `id`, where the operator's answer about it
   * goes: each robot's tracker keeps the state, and the merged list follows. None for an
   * unknown id.
   */
  std::vector<Report> reportsOf(std::uint32_t id) const;
  std::size_t robots() const { return reports_.size(); }

 private:
  struct Link {
    std::uint32_t robot_id;  ///< the id in the robot's own list
    std::size_t merged;      ///< index into merged_
  };
  void rebuild();

  TrackerParams params_;
  std::vector<std::vector<Victim>> reports_;  ///< per robot, the latest list
  std::vector<std::vector<Link>> links_;      ///< per robot
  std::vector<MergedVictim> merged_;
};

}  // namespace rugbot_victims
