// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The SLAM's parameters by name: the one list that the live nodelet's ROS parameters, the offline
// runner's and the benchmark's config file (the `slam:` section of config/rugbot.yaml) all read, so
// that a log and the robot are mapped with the same set.

#include <string>
#include <vector>

#include "rugbot_mapping/graph_slam.h"

namespace rugbot_mapping {

/** @brief One named field of GraphSlamParams. */
struct SlamParam {
  enum class Kind { Double, Int, Bool };
  std::string name;
  Kind kind;
  void* field;  ///< into the GraphSlamParams the list was made for
};

/** @brief Every tunable of `params`, by the name it has in config/rugbot.yaml's `slam:` section. */
std::vector<SlamParam> slamParams(GraphSlamParams& params);

/**
 * @brief Sets the parameter `name` to `value` (an Int must be whole, a Bool 0 or 1).
 * @throws std::invalid_argument for a name GraphSlamParams does not have or a value of the wrong kind.
 */
void setSlamParam(GraphSlamParams& params, const std::string& name, double value);

/** @brief The value of `name` as a double (a Bool as 0 or 1); throws like setSlamParam. */
double slamParam(GraphSlamParams& params, const std::string& name);

}  // namespace rugbot_mapping
