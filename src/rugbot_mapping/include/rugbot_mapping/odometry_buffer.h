// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <deque>

#include "rugbot_mapping/pose2d.h"

namespace rugbot_mapping {

/**
 * Odometry poses by time, interpolated at a scan's stamp: a scan is measured between two odometry
 * samples, rarely at one. The latest sample before it in a log can be a whole scan period old (the
 * Freiburg hospital log writes each step's odometry after its scan), and a turn of 0.26 rad with a
 * laser 0.22 m ahead of the wheels then starts every match 6 cm and a turn off.
 */
class OdometryBuffer {
 public:
  /** @param max_age [s] samples older than the newest by this much are dropped. */
  explicit OdometryBuffer(double max_age = 10.0) : max_age_(max_age) {}

  /** @brief Adds a sample; one older than the newest is ignored (a log is in time order). */
  void add(double time, const Pose2D& pose);

  /**
   * @brief The pose at `time`: interpolated between the samples around it, or the nearest
   * sample's if it is within `tolerance` [s] (the first and last scans of a log).
   * @return false if neither: no odometry covers the time yet.
   */
  bool at(double time, Pose2D* pose, double tolerance = 0.0) const;

  /** @brief True once a sample at or after `time` is in: at(time) will not change any more. */
  bool covers(double time) const { return !samples_.empty() && samples_.back().time >= time; }
  bool empty() const { return samples_.empty(); }

 private:
  struct Sample {
    double time;
    Pose2D pose;
  };
  double max_age_;
  std::deque<Sample> samples_;
};

}  // namespace rugbot_mapping
