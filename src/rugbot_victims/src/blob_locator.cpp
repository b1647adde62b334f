// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/blob_locator.h"

#include <algorithm>
#include <cmath>

namespace rugbot_victims {

Pinhole Pinhole::fromFov(int width, int height, double horizontal_fov) {
  Pinhole p;
  p.width = width;
  p.height = height;
  p.f = 0.5 * width / std::tan(0.5 * horizontal_fov);
  p.cx = 0.5 * (width - 1);
  p.cy = 0.5 * (height - 1);
  return p;
}

bool Pinhole::project(const Eigen::Vector3f& p, cv::Point* pixel) const {
  if (!(p.x() > 0.05f)) return false;  // behind, or too close to say
  const double u = cx - f * p.y() / p.x(), v = cy - f * p.z() / p.x();
  if (!(u > -0.5 && u < width - 0.5 && v > -0.5 && v < height - 0.5)) return false;
  *pixel = cv::Point(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
  return true;
}

std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   int min_support, double beyond) {
  if (mask.empty() || mask.type() != CV_8UC1 || camera.width <= 0 || camera.height <= 0) return {};
  // The mask may be a reduction of the image (the motion detector works on a smaller one).
  const double sx = static_cast<double>(mask.cols) / camera.width, sy = static_cast<double>(mask.rows) / camera.height;
  std::vector<float> xs, ys, zs;
  cv::Point px;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite() || !camera.project(p, &px)) continue;
    const int mx = std::min(mask.cols - 1, static_cast<int>(px.x * sx)), my = std::min(mask.rows - 1, static_cast<int>(px.y * sy));
    if (!mask.at<uint8_t>(my, mx)) continue;
    xs.push_back(p.x());
    ys.push_back(p.y());
    zs.push_back(p.z());
  }
  if (static_cast<int>(xs.size()) < std::max(1, min_support)) return {};
  auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  Location l;
  l.support = static_cast<int>(xs.size());
  l.position = Eigen::Vector3f(median(xs), median(ys), median(zs));
  const float range = l.position.norm();
  if (range > 1e-3f) l.position *= (range + static_cast<float>(beyond)) / range;
  return l;
}

}  // namespace rugbot_victims
