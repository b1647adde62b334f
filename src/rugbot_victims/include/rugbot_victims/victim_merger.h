// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "rugbot_victims/victim_tracker.h"

namespace rugbot_victims {

/** @brief One victim of the merged list: where the robots that saw it put it. */
struct MergedVictim {
  std::uint32_t id = 0;                     ///< 1, 2, 3 ... stable; never reused once gone
  VictimState state = VictimState::kPending;  ///< confirmed if any robot's operator confirmed it
  double x = 0.0, y = 0.0, z = 0.0;          ///< mean of its reports, in the common frame [m]
  std::vector<std::size_t> robots;           ///< which robots reported it (their indices, ascending)
  Victim best;                               ///< the report with the most detections (evidence, images)
};

/**
 * Merges the victim lists of several robots, each already in one common frame, into one list in
 * which a victim seen by two robots is one victim (the paper's point of autonomy: one operator
 * for many robots).
 *
 * Every update clusters all the robots' latest reports afresh: reports within merge_distance of
 * each other, whoever made them, are one victim (single linkage: a robot's own map drifts, and
 * one victim seen again from elsewhere can become two of its tracker's). So the merged list
 * depends on the lists alone, not on the order their reports came in. Joining each new report to
 * the merged victim nearest it when it came did depend on it: a report joined a phantom that
 * later moved away, and the other robot's report of the same victim then made a second one.
 *
 * Ids stay stable for the operator: a cluster takes the oldest id its reports had, each id goes
 * to the one cluster holding most of its reports, and a cluster with none gets the next new id.
 * When two merged victims become one, the later id goes and is never reused. A merged victim
 * whose reports all left their lists (a restarted tracker) keeps its last place, and a new report
 * there takes its id. A robot whose list loses an id has restarted its tracker: its ids are new
 * from then on.
 */
class VictimMerger {
 public:
  explicit VictimMerger(std::size_t robots, const TrackerParams& params = TrackerParams{});

  /** @brief Replaces robot `robot`'s list (its tracker's whole output, in the common frame). */
  void update(std::size_t robot, const std::vector<Victim>& victims);

  /** @brief The merged victims, by ascending id. */
  const std::vector<MergedVictim>& victims() const { return merged_; }

  /** @brief A robot's own victim: the robot's index and the id in its list. */
  struct Report {
    std::size_t robot = 0;
    std::uint32_t id = 0;
  };
  /**
   * @brief The robots' victims behind merged victim `id`, where the operator's answer about it
   * goes: each robot's tracker keeps the state, and the merged list follows. None for an
   * unknown id or one whose reports all left their lists.
   */
  std::vector<Report> reportsOf(std::uint32_t id) const;
  std::size_t robots() const { return reports_.size(); }

 private:
  void recluster();

  TrackerParams params_;
  std::vector<std::vector<Victim>> reports_;                 ///< per robot, the latest list
  std::vector<std::map<std::uint32_t, std::uint32_t>> ids_;  ///< per robot: its id -> merged id
  std::vector<MergedVictim> merged_;
  std::uint32_t next_id_ = 1;
};

}  // namespace rugbot_victims
