// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/blob_locator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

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
  if (!(std::isfinite(surface_gap) && surface_gap >= 0.0))
    throw std::invalid_argument("surface_gap must be a number of metres >= 0 (0: off)");
}

namespace {

/**
 * The indices of `ranges` on the surface deepest inside the blob: sorted by range, split where
 * consecutive ranges differ by more than `gap`, each surface scored by its points' depths inside
 * the mask (`inside`, px from its edge) squared, so a fringe one pixel wide weighs little.
 */
std::vector<std::size_t> bodySurface(const std::vector<float>& ranges, const std::vector<float>& inside, double gap,
                                     int min_support) {
  std::vector<std::size_t> order(ranges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ranges[a] < ranges[b]; });
  std::size_t best_begin = 0, best_end = order.size();
  double best_score = -1.0;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin + 1;
    while (end < order.size() && ranges[order[end]] - ranges[order[end - 1]] <= gap) ++end;
    double score = 0.0;
    for (std::size_t k = begin; k < end; ++k) score += static_cast<double>(inside[order[k]]) * inside[order[k]];
    if (static_cast<int>(end - begin) >= min_support && score > best_score) {
      best_score = score;
      best_begin = begin;
      best_end = end;
    }
    begin = end;
  }
  if (best_score < 0.0) return order;  // no surface alone has the support: all of them
  return std::vector<std::size_t>(order.begin() + static_cast<std::ptrdiff_t>(best_begin),
                                  order.begin() + static_cast<std::ptrdiff_t>(best_end));
}

}  // namespace

std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   const LocateParams& params) {
  if (mask.empty() || mask.type() != CV_8UC1 || camera.width <= 0 || camera.height <= 0) return {};
  // The mask may be a reduction of the image (the motion detector works on a smaller one).
  const double sx = static_cast<double>(mask.cols) / camera.width, sy = static_cast<double>(mask.rows) / camera.height;
  std::vector<float> xs, ys, zs, inside;
  cv::Mat depth_inside;  // [px] from the mask's edge, for telling the body from its fringe
  if (params.surface_gap > 0.0) cv::distanceTransform(mask, depth_inside, cv::DIST_L2, 3);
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
    if (!depth_inside.empty()) inside.push_back(depth_inside.at<float>(my, mx));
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
  if (params.surface_gap > 0.0) {
    std::vector<float> ranges(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) ranges[i] = std::sqrt(xs[i] * xs[i] + ys[i] * ys[i] + zs[i] * zs[i]);
    const std::vector<std::size_t> body = bodySurface(ranges, inside, params.surface_gap, std::max(1, params.min_support));
    std::vector<float> bx, by, bz;
    for (std::size_t i : body) bx.push_back(xs[i]), by.push_back(ys[i]), bz.push_back(zs[i]);
    xs.swap(bx), ys.swap(by), zs.swap(bz);
  }
  l.position = Eigen::Vector3f(median(xs), median(ys), median(zs));
  const float range = l.position.norm();
  if (range > 1e-3f) l.position *= (range + static_cast<float>(params.beyond)) / range;
  return l;
}

}  // namespace rugbot_victims
