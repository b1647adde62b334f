// SPDX-License-Identifier: BSD-3-Clause
// pluginlib exports of the paper's behaviours (kept out of the ROS-free core library).
#include <pluginlib/class_list_macros.hpp>

#include "rugbot_autonomy/back_off.h"
#include "rugbot_autonomy/largest_opening.h"
#include "rugbot_autonomy/motion_planner.h"
#include "rugbot_autonomy/obstacle_avoidance.h"
#include "rugbot_autonomy/victim_found.h"

PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::ObstacleAvoidance, rugbot_autonomy::Behaviour)
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::LargestOpening, rugbot_autonomy::Behaviour)
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::BackOff, rugbot_autonomy::Behaviour)
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::VictimFound, rugbot_autonomy::Behaviour)
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::MotionPlanner, rugbot_autonomy::Behaviour)
