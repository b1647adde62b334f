// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/slam_config.h"

#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "rugbot_mapping/slam_params.h"

namespace rugbot_mapping {

GraphSlamParams loadSlamConfig(const std::string& yaml_file, const std::string& section) {
  static const std::set<std::string> kNodeletOnly = {"map_frame", "odom_frame", "base_frame", "map_rate",
                                                      "save_on_shutdown"};
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_file + ": " + e.what());
  }
  const YAML::Node node = root[section];
  if (!node || !node.IsMap()) throw std::runtime_error(yaml_file + ": no '" + section + ":' section");
  GraphSlamParams params;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (kNodeletOnly.count(key)) continue;
    const std::string where = yaml_file + ": " + section + "/" + key;
    double value = 0.0;
    try {
      const std::string text = kv.second.as<std::string>();
      value = (text == "true" || text == "false") ? (text == "true" ? 1.0 : 0.0) : kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(where + ": not a number or true/false");
    }
    try {
      setSlamParam(params, key, value);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  try {
    params.validate();
  } catch (const std::exception& e) {
    throw std::runtime_error(yaml_file + ": " + section + ": " + e.what());
  }
  return params;
}

}  // namespace rugbot_mapping
