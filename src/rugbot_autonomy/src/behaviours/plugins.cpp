// SPDX-License-Identifier: BSD-3-Clause
// pluginlib exports of the paper's behaviours (kept out of the ROS-free core library).
#include <pluginlib/class_list_macros.hpp>

#include "rugbot_autonomy/obstacle_avoidance.h"

PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::ObstacleAvoidance, rugbot_autonomy::Behaviour)
