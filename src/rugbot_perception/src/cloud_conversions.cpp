// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/cloud_conversions.h"

namespace rugbot_perception {

std::string cloudProblem(const sensor_msgs::PointCloud2& c) {
  for (const char* name : {"x", "y", "z"}) {
    bool found = false;
    for (const sensor_msgs::PointField& f : c.fields) {
      if (f.name != name) continue;
      if (f.datatype != sensor_msgs::PointField::FLOAT32 || f.count != 1) return std::string("field ") + name + " is not one float32";
      if (f.offset + 4 > c.point_step) return std::string("field ") + name + " lies outside the point";
      found = true;
    }
    if (!found) return std::string("no field ") + name;
  }
  if (static_cast<std::size_t>(c.point_step) * c.width > c.row_step)
    return "row_step " + std::to_string(c.row_step) + " is shorter than " + std::to_string(c.width) + " points of " +
           std::to_string(c.point_step) + " bytes";
  if (c.data.size() != static_cast<std::size_t>(c.row_step) * c.height)
    return std::to_string(c.data.size()) + " bytes for " + std::to_string(c.height) + " rows of " + std::to_string(c.row_step);
  return "";
}

}  // namespace rugbot_perception
