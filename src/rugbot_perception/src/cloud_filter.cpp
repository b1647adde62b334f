// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/cloud_filter.h"

#include <cmath>
#include <stdexcept>

#include <pcl/filters/voxel_grid.h>

namespace rugbot_perception {

void CloudFilterParams::validate() const {
  if (!(min_range >= 0.0 && max_range > min_range)) throw std::invalid_argument("cloud filter: need 0 <= min_range < max_range");
  if (!(jump_abs > 0.0 && jump_rel >= 0.0)) throw std::invalid_argument("cloud filter: need jump_abs > 0, jump_rel >= 0");
  if (min_support < 0 || min_support > 8) throw std::invalid_argument("cloud filter: min_support must be 0..8");
  if (!(voxel >= 0.0)) throw std::invalid_argument("cloud filter: voxel must be >= 0 (0: off)");
  if (keep_organised && voxel > 0.0) throw std::invalid_argument("cloud filter: keep_organised needs voxel 0");
}

CloudFilter::CloudFilter(const CloudFilterParams& params) : params_(params) { params_.validate(); }

void CloudFilter::filter(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Isometry3f& sensor_to_base,
                         const Eigen::Isometry3f& sensor_to_target, pcl::PointCloud<pcl::PointXYZ>* out,
                         CloudFilterStats* stats_out) const {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  if (static_cast<std::size_t>(w) * h != cloud.size() || h < 1)
    throw std::invalid_argument("cloud filter: the cloud is not organised (width " + std::to_string(w) + " x height " +
                                std::to_string(h) + " != " + std::to_string(cloud.size()) + " points)");
  CloudFilterStats stats;
  stats.input = cloud.size();
  const float lo = static_cast<float>(params_.min_range), hi = static_cast<float>(params_.max_range);
  range_.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ& p = cloud[i];
    const float r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (!std::isfinite(r)) {
      ++stats.invalid;
      range_[i] = NAN;
    } else if (r < lo || r > hi) {
      ++stats.range;
      range_[i] = NAN;
    } else {
      range_[i] = r;
    }
  }
  pcl::PointCloud<pcl::PointXYZ> kept;
  const pcl::PointXYZ removed(NAN, NAN, NAN);
  kept.reserve(cloud.size());
  const float jump_abs = static_cast<float>(params_.jump_abs), jump_rel = static_cast<float>(params_.jump_rel);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float r = range_[static_cast<std::size_t>(v) * w + u];
      // In an organised output every pixel has its place; `drop` fills it with NaN.
      auto drop = [&] {
        if (params_.keep_organised) kept.push_back(removed);
      };
      if (std::isnan(r)) {
        drop();
        continue;
      }
      int support = 0;
      const float jump = jump_abs + jump_rel * r;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du || dv) && uu >= 0 && vv >= 0 && uu < w && vv < h)
            support += std::abs(range_[static_cast<std::size_t>(vv) * w + uu] - r) <= jump;  // NaN: false
        }
      if (support < params_.min_support) {
        ++stats.unsupported;
        drop();
        continue;
      }
      const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(v) * w + u];
      const Eigen::Vector3f q(p.x, p.y, p.z);
      if (params_.body.contains(sensor_to_base * q)) {
        ++stats.body;
        drop();
        continue;
      }
      const Eigen::Vector3f t = sensor_to_target * q;
      kept.push_back(pcl::PointXYZ(t.x(), t.y(), t.z()));
    }
  if (params_.voxel > 0.0) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setLeafSize(static_cast<float>(params_.voxel), static_cast<float>(params_.voxel), static_cast<float>(params_.voxel));
    grid.setInputCloud(kept.makeShared());
    grid.filter(*out);
  } else {
    out->swap(kept);
  }
  if (params_.keep_organised) {
    out->width = static_cast<uint32_t>(w);
    out->height = static_cast<uint32_t>(h);
    out->is_dense = false;
    stats.output = stats.input - stats.invalid - stats.range - stats.unsupported - stats.body;
  } else {
    out->width = static_cast<uint32_t>(out->size());
    out->height = 1;
    out->is_dense = true;
    stats.output = out->size();
  }
  if (stats_out) *stats_out = stats;
}

}  // namespace rugbot_perception
