// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/blob_locator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void LocateParams::validate() const {
  if (min_support < 1) throw std::invalid_argument("min_support must be at least 1");
  if (!(min_coverage >= 0.0 && min_coverage <= 1.0)) throw std::invalid_argument("min_coverage must be in [0, 1] (0: any)");
  if (!(std::isfinite(beyond) && beyond >= 0.0)) throw std::invalid_argument("centre_beyond must be a number of metres >= 0");
}

std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   const LocateParams& params) {
  if (mask.empty() || mask.type() != CV_8UC1 || camera.width <= 0 || camera.height <= 0) return {};
  // The mask may be a reduction of the image (the motion detector works on a smaller one).
  const double sx = static_cast<double>(mask.cols) / camera.width, sy = static_cast<double>(mask.rows) / camera.height;
  std::vector<float> xs, ys, zs;
  // Where the depth camera sees in the image (the box of every point's pixel) and how densely.
  cv::Point lo(camera.width, camera.height), hi(-1, -1);
  std::size_t in_image = 0;
  cv::Point px;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite() || !camera.project(p, &px)) continue;
    ++in_image;
    lo = cv::Point(std::min(lo.x, px.x), std::min(lo.y, px.y));
    hi = cv::Point(std::max(hi.x, px.x), std::max(hi.y, px.y));
    const int mx = std::min(mask.cols - 1, static_cast<int>(px.x * sx)), my = std::min(mask.rows - 1, static_cast<int>(px.y * sy));
    if (!mask.at<uint8_t>(my, mx)) continue;
    xs.push_back(p.x());
    ys.push_back(p.y());
    zs.push_back(p.z());
  }
  Location l;
  l.support = static_cast<int>(xs.size());
  if (l.support < std::max(1, params.min_support)) return {};
  // Against the density where the depth camera sees, so a coarser cloud (a bag's) is judged alike.
  const double view_density = in_image / (static_cast<double>(hi.x - lo.x + 1) * (hi.y - lo.y + 1));  // [1/px]
  const double blob_pixels = std::max(1, cv::countNonZero(mask)) / (sx * sy);  // at the image's size
  l.coverage = l.support / blob_pixels / view_density;
  if (l.coverage < params.min_coverage) return {};
  auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  l.position = Eigen::Vector3f(median(xs), median(ys), median(zs));
  const float range = l.position.norm();
  if (range > 1e-3f) l.position *= (range + static_cast<float>(params.beyond)) / range;
  return l;
}

}  // namespace rugbot_victims
