// SPDX-License-Identifier: BSD-3-Clause
// Images and clouds for the detector nodelets (validation first, so a bad message is refused
// with a reason instead of being read out of bounds), and victims for the tracker and merger.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <sensor_msgs/Image.h>
#include <rugbot_msgs/Victim.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_victims/victim_tracker.h"

namespace rugbot_victims {

/** @brief Why an image cannot be read ("" when it can): empty, unknown encoding, sizes that do not add up. */
std::string imageProblem(const sensor_msgs::Image& msg);

/**
 * @brief The image as a cv::Mat sharing the message's data: BGR8 or MONO8 for 8-bit colour and
 * grey (`grey_or_bgr`), or 32FC1. Call imageProblem() first; throws on a wrong encoding.
 */
cv::Mat toMat(const sensor_msgs::ImageConstPtr& msg, bool thermal);

rugbot_msgs::Victim toMsg(const Victim& v);
Victim fromMsg(const rugbot_msgs::Victim& m);

/**
 * @brief A victim for rviz (paper Fig. 2): a sphere coloured by state (red pending, yellow
 * confirmed, grey discarded) and `label` above it, in `header`'s frame.
 */
void appendMarkers(const rugbot_msgs::Victim& v, const std::string& label, const std_msgs::Header& header,
                   visualization_msgs::MarkerArray* markers);

/** The latest depth cloud, handed out as points in a camera's frame (for locating blobs). */
class DepthCloud {
 public:
  explicit DepthCloud(const tf2_ros::Buffer& tf) : tf_(tf) {}
  void set(const sensor_msgs::PointCloud2ConstPtr& cloud);
  /**
   * @brief The latest cloud's points in `frame` (NaN points left out); false with `error`
   * set when there is no cloud, it is older than `max_age` against `stamp`, it lacks x/y/z
   * float fields, or tf cannot relate the frames.
   */
  bool pointsIn(const std::string& frame, const ros::Time& stamp, double max_age, std::vector<Eigen::Vector3f>* points,
                std::string* error) const;

 private:
  const tf2_ros::Buffer& tf_;
  mutable std::mutex mutex_;
  sensor_msgs::PointCloud2ConstPtr cloud_;
};

}  // namespace rugbot_victims
