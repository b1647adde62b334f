// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace rugbot_victims {

enum class Source : std::uint8_t { kMotion = 0, kThermal = 1, kCo2 = 2 };  ///< VictimDetection order
enum class VictimState : std::uint8_t { kPending = 0, kConfirmed = 1, kDiscarded = 2 };  ///< Victim order

/** @brief One detector's evidence, located in the map frame [m]. */
struct Detection {
  Source source = Source::kThermal;
  double x = 0.0, y = 0.0, z = 0.0;
  double confidence = 1.0;          ///< [0..1]
  double temperature = 0.0 / 0.0;   ///< [deg C], NaN when not measured
  double time = 0.0;                ///< [s]
  /// Where the camera was [m], NaN when not known: the detection lies on its line of sight.
  double view_x = 0.0 / 0.0, view_y = 0.0 / 0.0;
};

/** @brief A numbered victim on the map. */
struct Victim {
  std::uint32_t id = 0;
  VictimState state = VictimState::kPending;
  double x = 0.0, y = 0.0, z = 0.0;    ///< confidence-weighted mean of its detections [m]
  std::array<double, 3> evidence{};    ///< per Source, 1 - prod(1 - confidence) [0..1]
  std::uint32_t detections = 0;
  double temperature = 0.0 / 0.0;      ///< highest seen [deg C]
  double first_seen = 0.0, last_seen = 0.0;  ///< [s]
};

/** @brief Tracker parameters. */
struct TrackerParams {
  double merge_distance = 0.5;  ///< [m] a detection this close to a victim joins it
  /// A place detected this often is a victim. One detection alone is mostly noise (a motion blob
  /// on a wall, a warm head's pixels placed on the wall behind it); a victim in view is detected
  /// at the cameras' 5 Hz.
  int min_detections = 2;
  /// [m] A detection with no victim near it, but on a victim's line of sight within this depth
  /// of it (nearer or farther, within merge_distance across), is that victim placed at another
  /// depth: the camera and the SwissRanger are 8 cm apart, so a blob at a body's outline takes
  /// the depth of the wall beyond or of a wall's end in front. 0: off.
  double sight_depth = 1.0;
  void validate() const;
};

/**
 * Fuses located detections into victims with stable ids 1, 2, 3 ... A detection joins the
 * nearest victim or candidate within merge_distance, whatever its state, so a confirmed or
 * discarded victim is never reported again. A detection near none that lies on a victim's line
 * of sight within sight_depth of it strengthens that victim and leaves its place alone.
 * Otherwise it starts a new candidate. A candidate is
 * no victim yet: it has no id and is not listed; at min_detections detections it becomes the
 * next numbered, pending victim.
 */
class VictimTracker {
 public:
  explicit VictimTracker(const TrackerParams& params);

  /** @brief Adds a detection; returns the id of the victim it joined or made, 0 for a candidate. */
  std::uint32_t add(const Detection& d);
  /**
   * @brief Evidence without a place of its own (CO2 at the robot): strengthens every victim
   * within `radius` of (x, y); never creates one. Returns how many it strengthened.
   */
  std::size_t support(Source source, double x, double y, double radius, double confidence, double time);
  /** @brief The operator's answer. Returns false for an unknown id. */
  bool confirm(std::uint32_t id, bool accept);

  const std::vector<Victim>& victims() const { return victims_; }
  const Victim* find(std::uint32_t id) const;

 private:
  TrackerParams params_;
  std::vector<Victim> victims_;
  std::vector<double> weights_;  ///< summed confidences behind each victim's mean position
  std::vector<Victim> candidates_;  ///< id 0, fewer than min_detections detections
  std::vector<double> candidate_weights_;
};

}  // namespace rugbot_victims
