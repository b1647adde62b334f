// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A recorded 2D laser log (a bag) read as the SLAM needs it: every scan with the laser's pose by
// odometry at the scan's stamp. Shared by the offline runner, the benchmark and the log tests.

#include <string>
#include <vector>

#include "rugbot_mapping/pose2d.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {

struct LogScan {
  PlanarScan scan;
  double time = 0.0;   ///< the scan's stamp [s]
  Pose2D odometry;     ///< the laser's pose in the odometry frame at `time` (the robot's pose times the mount)
  double tilt = 0.0;   ///< [rad] from the odometry's orientation
};

struct LaserLog {
  std::vector<LogScan> scans;
  /// The laser in the odometry's child frame (base_link), from /tf_static; identity if the bag has none.
  Pose2D mount;
  std::string base_frame, laser_frame;
  std::size_t without_odometry = 0;  ///< scans no odometry sample covered (before the first one)
  double duration() const { return scans.size() < 2 ? 0.0 : scans.back().time - scans.front().time; }
};

struct LogTopics {
  std::string scan = "/scan", odom = "/odom";
  double first = 0.0, last = 1e300;  ///< [s] only the scans stamped within (a piece of a log)
  std::size_t limit = static_cast<std::size_t>(-1);  ///< at most this many scans
};

/**
 * @brief Reads a bag: the mount from /tf_static (odometry's child frame to the scans' frame, a chain
 * of static transforms if need be), odometry interpolated at each scan's stamp (a scan whose
 * odometry comes later in the bag waits for it). Throws std::runtime_error naming the bag and what
 * is missing (no scans on the topic, no odometry at all).
 */
LaserLog readLaserLog(const std::string& bag_path, const LogTopics& topics = LogTopics{});

/** @brief The laser's poses by odometry, one a scan: the trajectory of the SLAM without matching. */
std::vector<StampedPose> odometryTrajectory(const LaserLog& log);

}  // namespace rugbot_mapping
