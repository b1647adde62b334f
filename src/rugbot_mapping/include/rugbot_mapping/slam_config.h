// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "rugbot_mapping/graph_slam.h"

namespace rugbot_mapping {

/**
 * @brief The SLAM's parameters from a YAML file's `section` (config/rugbot.yaml's `slam:`, the set
 * the live nodelet loads): each key a name of slamParams(), the ones not given at their defaults.
 * Keys that only the live nodelet reads (frames, map rate, saving) are skipped.
 * @throws std::runtime_error naming the file and the key for a missing file or section, an unknown
 * key, a value of the wrong kind, or a set GraphSlamParams::validate() refuses.
 */
GraphSlamParams loadSlamConfig(const std::string& yaml_file, const std::string& section = "slam");

}  // namespace rugbot_mapping
