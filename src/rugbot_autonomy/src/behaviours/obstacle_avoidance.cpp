// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/obstacle_avoidance.h"

#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::Direction;
using rugbot_perception::Flag;

void ObstacleAvoidance::onInitialize(const ParameterSource& params) {
  v_fwd_ = params.get("v_fwd", v_fwd_);
  v_rot_ = params.get("v_rot", v_rot_);
  if (!(v_fwd_ >= 0.0 && v_rot_ >= 0.0))
    throw std::invalid_argument(name() + ": v_fwd and v_rot must be >= 0");
}

Status ObstacleAvoidance::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  const auto& obstacle = (*in.situation)[Flag::kObstacle];
  const double forward = v_fwd_ * (1.0 - obstacle[Direction::kFront]);
  cmd->left = forward - v_rot_ * obstacle[Direction::kRight];   // Eq. (2)
  cmd->right = forward - v_rot_ * obstacle[Direction::kLeft];   // Eq. (3)
  return Status::kFinished;  // stateless: MotionSequenceNotFinished is always false
}

}  // namespace rugbot_autonomy
