// SPDX-License-Identifier: BSD-3-Clause
// Message <-> core conversions (the only place where perception's cores meet ROS types).
#pragma once

#include <rugbot_msgs/Situation.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_perception/laser_scan.h"
#include "rugbot_perception/situation.h"

namespace rugbot_perception {

LaserScan fromMsg(const sensor_msgs::LaserScan& msg);
Situation fromMsg(const rugbot_msgs::Situation& msg);
rugbot_msgs::Situation toMsg(const Situation& situation, const std_msgs::Header& header);

}  // namespace rugbot_perception
