// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_operator/teleop_mapping.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_operator {

void TeleopMappingParams::validate() const {
  if (!(max_speed > 0.0 && turn_share > 0.0 && turn_share <= 1.0 && deadzone >= 0.0 && deadzone < 1.0 &&
        axis_forward >= 0 && axis_turn >= 0 && deadman_button >= -1))
    throw std::invalid_argument("teleop: max_speed > 0, turn_share in (0, 1], deadzone in [0, 1), axes >= 0, "
                                "deadman_button >= -1");
}

TeleopMapping::TeleopMapping(const TeleopMappingParams& params) : params_(params) { params_.validate(); }

TeleopCommand TeleopMapping::mix(double forward, double turn) const {
  // Positive turn is to the left (REP 103): the right belt faster.
  const double v = params_.max_speed * forward, w = params_.max_speed * params_.turn_share * turn;
  TeleopCommand c{std::clamp(v - w, -params_.max_speed, params_.max_speed),
                  std::clamp(v + w, -params_.max_speed, params_.max_speed)};
  return c;
}

std::optional<TeleopCommand> TeleopMapping::fromJoystick(const JoystickState& js) const {
  if (params_.deadman_button >= 0 && !js.button(static_cast<std::size_t>(params_.deadman_button))) return std::nullopt;
  auto dead = [this](double a) {
    if (std::abs(a) <= params_.deadzone) return 0.0;
    return std::copysign((std::abs(a) - params_.deadzone) / (1.0 - params_.deadzone), a);
  };
  const double forward = -dead(js.axis(static_cast<std::size_t>(params_.axis_forward)));
  const double turn = -dead(js.axis(static_cast<std::size_t>(params_.axis_turn)));
  if (params_.deadman_button < 0 && forward == 0.0 && turn == 0.0) return std::nullopt;
  return mix(forward, turn);
}

TeleopCommand TeleopMapping::fromKeys(const TeleopKeys& k) const {
  const double forward = (k.forward ? 1.0 : 0.0) - (k.backward ? 1.0 : 0.0);
  const double turn = (k.left ? 1.0 : 0.0) - (k.right ? 1.0 : 0.0);
  return mix(forward * 0.6, turn);  // keys are all or nothing: a gentler forward
}

}  // namespace rugbot_operator
