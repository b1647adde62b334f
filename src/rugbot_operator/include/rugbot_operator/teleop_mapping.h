// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <optional>

#include "rugbot_operator/joystick.h"

namespace rugbot_operator {

/** @brief Track speeds [m/s] the operator asks for. */
struct TeleopCommand {
  double left = 0.0, right = 0.0;
};

/** @brief Keys of the keyboard teleop held now (arrows or WASD). */
struct TeleopKeys {
  bool forward = false, backward = false, left = false, right = false;
  bool any() const { return forward || backward || left || right; }
};

struct TeleopMappingParams {
  double max_speed = 0.4;     ///< [m/s] a belt at full stick or a held forward key
  double turn_share = 0.6;    ///< of max_speed the turn takes (full stick sideways)
  double deadzone = 0.1;      ///< stick travel ignored around the centre
  int axis_forward = 1;       ///< stick axes (the left stick of most pads); up is negative
  int axis_turn = 0;          ///< left is negative
  int deadman_button = 4;     ///< held to drive (-1: none; the stick alone drives)
  void validate() const;
};

/**
 * The operator's sticks and keys as belt speeds: forward and turn mixed differentially, scaled to
 * max_speed and clamped. A joystick commands only while its deadman button is held (a pad left on
 * the desk does not drive), and only outside the deadzone.
 */
class TeleopMapping {
 public:
  explicit TeleopMapping(const TeleopMappingParams& params = {});
  /** @brief The command, or none when the joystick is not asking to drive. */
  std::optional<TeleopCommand> fromJoystick(const JoystickState& js) const;
  /** @brief The command for the held keys (zero when none). */
  TeleopCommand fromKeys(const TeleopKeys& keys) const;

 private:
  TeleopCommand mix(double forward, double turn) const;
  TeleopMappingParams params_;
};

}  // namespace rugbot_operator
