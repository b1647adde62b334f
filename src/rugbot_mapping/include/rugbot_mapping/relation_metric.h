// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include "rugbot_mapping/pose2d.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {

/** @brief One ground-truth relation: the pose at t2 in the frame of the pose at t1. */
struct Relation {
  double t1 = 0.0, t2 = 0.0;
  Pose2D delta;
};

/** @brief Reads `t1 t2 x y z roll pitch yaw` lines; throws naming the file and line. */
std::vector<Relation> readRelations(const std::string& path);

/** @brief Mean and standard deviation of the absolute errors, and how many relations were scored. */
struct RelationErrors {
  double translation_mean = 0.0, translation_std = 0.0;  ///< [m]
  double rotation_mean = 0.0, rotation_std = 0.0;        ///< [deg]
  std::size_t scored = 0, missing = 0;  ///< relations without both poses in the trajectory
};

/**
 * The relation metric of Kuemmerle et al. 2009: for each relation, the error of the estimated
 * relative pose against the true one, (est(t1)^-1 est(t2)) (-) delta; a pose is the trajectory's
 * pose nearest the relation's time, if within `tolerance` [s]. The trajectory is sorted by time.
 */
RelationErrors relationErrors(const std::vector<StampedPose>& trajectory, const std::vector<Relation>& relations,
                              double tolerance = 0.001);

/** @brief The frame a relation set's poses are of: the robot's (base) or its laser's. */
enum class RelationFrame { Base, Laser };
const char* frameName(RelationFrame frame);

/**
 * @brief A laser's trajectory in `frame`: as it is, or the robot's (each pose times the inverse of
 * `mount`, the laser in base_link).
 */
std::vector<StampedPose> inFrame(const std::vector<StampedPose>& laser, const Pose2D& mount, RelationFrame frame);

/**
 * @brief Which frame a relation set describes, read from the ground truth and the odometry alone
 * (no SLAM): over the short relations that turn more than 0.5 rad, the frame whose odometry
 * agrees with them better. With the laser ahead of the wheels the two differ by the mount times
 * the turn; the benchmark's logs do not say which frame their relations are of, and they differ
 * (Freiburg 079's are the laser's, the hospital's the robot's).
 * @param laser_odometry the laser's poses by odometry at the scans' stamps; @param mount the laser in base.
 * @return Base if the mount is under 1 cm or fewer than 10 such relations have both poses.
 */
RelationFrame relationFrame(const std::vector<StampedPose>& laser_odometry, const Pose2D& mount,
                            const std::vector<Relation>& relations);

/** @brief "relation errors (N relations, M without poses): translation ... m, rotation ... deg". */
std::string describe(const RelationErrors& e);

}  // namespace rugbot_mapping
