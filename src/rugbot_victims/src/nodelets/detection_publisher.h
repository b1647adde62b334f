// SPDX-License-Identifier: BSD-3-Clause
// What the image detectors share: publishing a located detection with the image it came from.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include <memory>

#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/VictimDetection.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_victims/blob.h"
#include "rugbot_victims/blob_locator.h"
#include "rugbot_victims/ros_conversions.h"

namespace rugbot_victims {

/** The SwissRanger cloud and the tf to place it: what every locating detector subscribes to. */
struct DepthSource {
  explicit DepthSource(ros::NodeHandle& nh)
      : listener(buffer, nh), depth(buffer),
        sub(nh.subscribe<sensor_msgs::PointCloud2>(
            "swissranger/points", 1,
            rugbot_common::guarded("victims: swissranger/points",
                                   [this](const sensor_msgs::PointCloud2ConstPtr& m) { depth.set(m); }))) {}
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener;
  DepthCloud depth;
  ros::Subscriber sub;
};

/** The detectors' shared locating parameters (`centre_beyond`, `min_coverage`, `surface_gap`) from `pnh`; not validated. */
inline LocateParams locateParams(const ros::NodeHandle& pnh) {
  LocateParams p;
  p.beyond = 0.15;
  p.min_coverage = 0.3;
  pnh.param("centre_beyond", p.beyond, p.beyond);
  pnh.param("min_coverage", p.min_coverage, p.min_coverage);
  p.surface_gap = 0.2;
  pnh.param("surface_gap", p.surface_gap, p.surface_gap);
  return p;
}

/**
 * @brief Locates `blob` from the depth cloud in the image's frame and publishes the detection;
 * false with `why` when it has no place (no cloud, too little measured behind it).
 */
inline bool publishLocated(const ros::Publisher& pub, const DepthCloud& depth, double max_cloud_age,
                           const sensor_msgs::ImageConstPtr& image, const Pinhole& camera, const Blob& blob,
                           uint8_t source, float confidence, float temperature, const LocateParams& locate,
                           std::string* why) {
  std::vector<Eigen::Vector3f> points;
  if (!depth.pointsIn(image->header.frame_id, image->header.stamp, max_cloud_age, &points, why)) return false;
  const auto where = locateBlob(blob.mask, camera, points, locate);
  if (!where) {
    char text[160];
    std::snprintf(text, sizeof text, "fewer than %d depth points behind the blob, or their coverage under %.2f (the blob lies "
                  "mostly outside the depth camera's view)", locate.min_support, locate.min_coverage);
    *why = text;
    return false;
  }
  rugbot_msgs::VictimDetection d;
  d.header = image->header;
  d.source = source;
  d.has_position = true;
  d.position.x = where->position.x();
  d.position.y = where->position.y();
  d.position.z = where->position.z();
  d.confidence = confidence;
  d.temperature = temperature;
  d.image = *image;
  pub.publish(d);
  return true;
}

}  // namespace rugbot_victims
