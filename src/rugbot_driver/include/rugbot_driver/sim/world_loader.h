// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

/** @brief A world file that cannot be used; what() reads "file:line: reason". */
class WorldError : public std::runtime_error {
 public:
  WorldError(const std::string& file, int line, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 0 when the parser gave none
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

struct WorldLoaderOptions {
  /// Folders searched for `model://name` (before GAZEBO_MODEL_PATH); the world file's own
  /// `models/` folder (or its parent's) is always searched first.
  std::vector<std::string> model_paths;
};

/**
 * Reads a Gazebo SDF world with libsdformat into the simulator's World: every collision of every
 * model (nested and included ones too) with its pose in the world, surface colour from the
 * link's visual material, temperature from the rugbot_thermal / rugbot_victim plugins, and the
 * victims. Each element the simulator does not model (lights, actors, unsupported geometry,
 * joints, unknown plugins) is skipped with one warning per kind, appended to `warnings`.
 * @throws WorldError with the file, line and reason when the file cannot be used.
 */
World loadWorld(const std::string& path, std::vector<std::string>* warnings,
                const WorldLoaderOptions& options = WorldLoaderOptions());

}  // namespace sim
}  // namespace rugbot_driver
