// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>

#include "rugbot_perception/attitude_monitor.h"
#include "rugbot_perception/front_laser_severity.h"
#include "rugbot_perception/inclined_laser_hazards.h"
#include "rugbot_perception/situation.h"
#include "rugbot_perception/victim_flags.h"

namespace rugbot_perception {

/** @brief Static flag priorities S.f_i.p [0..1], indexed by Flag (config/rugbot.yaml). */
struct SituationParams {
  std::array<double, kNumFlags> priorities = {
      0.5,  // obstacle
      0.9,  // ditch
      0.9,  // roll_pitch
      0.8,  // stuck
      0.8,  // motors_stalling
      1.0,  // ir_detected_victim
      1.0,  // motion_detector_detected_victim
      1.0,  // detected_victim_waiting_for_user
      0.3,  // planner_timer
  };
  void validate() const;
};

/** Fills a Situation from the analysers' results, every flag with its static priority. */
class SituationBuilder {
 public:
  explicit SituationBuilder(const SituationParams& params);

  /** @brief A situation with every flag cleared and its priority filled in. */
  Situation empty() const;
  /** @brief Sets the Obstacle flag from the front laser's severities. */
  static void applyFrontLaser(const FrontSeverities& front, Situation* situation);
  /**
   * @brief Adds the inclined laser (Remark 3.2): its obstacle severities override the front
   * laser's per direction only where more critical; a fall sets Ditch, not Obstacle.
   */
  static void applyInclinedLaser(const InclinedHazards& hazards, Situation* situation);
  /** @brief Sets Stuck (severity 1, no direction). */
  static void applyStuck(bool stuck, Situation* situation);
  /** @brief Sets RollPitch from the gyro's attitude. */
  static void applyAttitude(const AttitudeSeverity& attitude, Situation* situation);
  /** @brief Sets MotorsStalling: a stalled track blocks its side, the flipper the front. */
  static void applyStall(bool left, bool right, bool flipper, Situation* situation);
  /** @brief Sets the three victim flags (severity 1, no direction). */
  static void applyVictims(const VictimFlags& victims, Situation* situation);

 private:
  SituationParams params_;
};

}  // namespace rugbot_perception
