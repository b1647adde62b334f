// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>

namespace rugbot_perception {

/** @brief The Situation's flags (paper Sec. III-C); order matches rugbot_msgs/SituationFlag. */
enum class Flag : std::size_t {
  kObstacle = 0,
  kDitch,
  kRollPitch,
  kStuck,
  kMotorsStalling,
  kIrDetectedVictim,
  kMotionDetectorDetectedVictim,
  kDetectedVictimWaitingForUser,
  kPlannerTimer,
};
constexpr std::size_t kNumFlags = 9;

/** @brief Directions of the directional severities; order matches rugbot_msgs/SituationFlag. */
enum class Direction : std::size_t { kFront = 0, kLeft, kRight, kBack };
constexpr std::size_t kNumDirections = 4;

/** @brief Name of a flag as in config/rugbot.yaml and autonomy/state ("obstacle", ...). */
const char* flagName(Flag flag);

/** @brief One flag: S.f_i, its static priority S.f_i.p and its severities S.f_i.s[Dir]. */
struct FlagState {
  bool set = false;
  double priority = 0.0;  ///< static, from config [0..1]
  double severity = 0.0;  ///< runtime [0..1]
  std::array<double, kNumDirections> directional{};  ///< [0..1] per Direction

  double& operator[](Direction d) { return directional[static_cast<std::size_t>(d)]; }
  double operator[](Direction d) const { return directional[static_cast<std::size_t>(d)]; }
};

/** The robot's current situation: every flag with its priority and severities. */
struct Situation {
  std::array<FlagState, kNumFlags> flags{};

  FlagState& operator[](Flag f) { return flags[static_cast<std::size_t>(f)]; }
  const FlagState& operator[](Flag f) const { return flags[static_cast<std::size_t>(f)]; }
};

}  // namespace rugbot_perception
