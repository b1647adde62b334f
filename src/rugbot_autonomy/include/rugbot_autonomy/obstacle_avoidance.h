// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_autonomy/behaviour.h"

namespace rugbot_autonomy {

/**
 * The default behaviour (paper Sec. III-E.1): stateless and reactive, it drives by the Obstacle
 * flag's directional severities with Eq. (2) and (3):
 *   v_L = V_Fwd (1 - s[Front]) - V_Rot s[Right],  v_R = V_Fwd (1 - s[Front]) - V_Rot s[Left].
 * Parameters: v_fwd, v_rot [m/s] (Table I: 1.75, 1.25).
 */
class ObstacleAvoidance : public Behaviour {
 public:
  ObstacleAvoidance() = default;

 protected:
  double defaultPriority() const override { return 0.5; }
  double defaultFlagPriority(rugbot_perception::Flag f) const override {
    return f == rugbot_perception::Flag::kObstacle ? 1.0 : 0.0;
  }
  void onInitialize(const ParameterSource& params) override;
  Status onRunning(const BehaviourInput& in, TrackCommand* cmd) override;

 private:
  double v_fwd_ = 1.75;
  double v_rot_ = 1.25;
};

}  // namespace rugbot_autonomy
