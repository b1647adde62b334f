// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "rugbot_victims/victim_tracker.h"

namespace rugbot_victims {

/**
 * The victims report a rescue team reads after the run: `victims.md` in `directory` (one row per
 * victim: number, state, position, evidence per sensor, temperature, times), rewritten whole
 * (through a temporary file and a rename, so a reader never sees half a table) at every change,
 * and the camera and thermal images of each victim's first detection as PNG files beside it.
 */
class VictimsReport {
 public:
  /** @brief Creates `directory`; throws std::runtime_error naming it when it cannot. */
  explicit VictimsReport(const std::string& directory, const std::string& map_frame);

  void write(const std::vector<Victim>& victims) const;
  /** @brief A BGR or grey camera image; returns the file's name, "" if not written. */
  std::string saveCamera(std::uint32_t id, const cv::Mat& image);
  /** @brief A thermal image in deg C, false-coloured over 15-45 deg C. */
  std::string saveThermal(std::uint32_t id, const cv::Mat& celsius);
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_, map_frame_;
  std::vector<std::pair<std::uint32_t, std::string>> images_;  // (victim, file) for the table
};

}  // namespace rugbot_victims
