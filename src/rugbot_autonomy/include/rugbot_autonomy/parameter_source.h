// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <map>
#include <string>

namespace rugbot_autonomy {

/** Where a behaviour reads its parameters: ROS parameters in the nodelet, a map in tests. */
class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  /** @brief The value under `key` (relative to the behaviour's namespace), or the default. */
  virtual double get(const std::string& key, double default_value) const = 0;
};

/** @brief A ParameterSource over a map, for tests and tools. */
class MapParameterSource : public ParameterSource {
 public:
  explicit MapParameterSource(std::map<std::string, double> values = {}) : values_(std::move(values)) {}
  double get(const std::string& key, double default_value) const override {
    const auto it = values_.find(key);
    return it == values_.end() ? default_value : it->second;
  }

 private:
  std::map<std::string, double> values_;
};

}  // namespace rugbot_autonomy
