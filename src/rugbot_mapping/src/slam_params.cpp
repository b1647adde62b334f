// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/slam_params.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_mapping {

std::vector<SlamParam> slamParams(GraphSlamParams& p) {
  using K = SlamParam::Kind;
  return {
      {"matching", K::Bool, &p.matching},
      {"resolution", K::Double, &p.front.grid.resolution},
      {"max_range", K::Double, &p.front.max_range},
      {"max_free_range", K::Double, &p.front.max_free_range},
      {"max_tilt", K::Double, &p.front.max_tilt},
      {"matcher_levels", K::Int, &p.front.matcher.levels},
      {"matcher_max_correction", K::Double, &p.front.matcher.max_correction},
      {"icp_iterations", K::Int, &p.icp.iterations},
      {"icp_max_distance", K::Double, &p.icp.max_distance},
      {"icp_min_distance", K::Double, &p.icp.min_distance},
      {"icp_gate_per_metre", K::Double, &p.icp.gate_per_metre},
      {"icp_huber", K::Double, &p.icp.huber},
      {"icp_prior_weight", K::Double, &p.icp.prior_weight},
      {"icp_max_correction", K::Double, &p.icp.max_correction},
      {"icp_keyframes", K::Int, &p.icp_keyframes},
      {"recover_below", K::Double, &p.recover_below},
      {"recover_window", K::Double, &p.recover_window},
      {"recover_angle_window", K::Double, &p.recover_angle_window},
      {"doubt_below", K::Double, &p.doubt_below},
      {"doubt_jump", K::Double, &p.doubt_jump},
      {"doubt_turn", K::Double, &p.doubt_turn},
      {"doubt_max_run", K::Int, &p.doubt_max_run},
      {"keyframe_distance", K::Double, &p.keyframe_distance},
      {"keyframe_angle", K::Double, &p.keyframe_angle},
      {"local_keyframes", K::Int, &p.local_keyframes},
      {"loop_min_separation", K::Int, &p.loop_min_separation},
      {"loop_radius", K::Double, &p.loop_radius},
      {"loop_candidates", K::Int, &p.loop_candidates},
      {"loop_every", K::Int, &p.loop_every},
      {"loop_window", K::Double, &p.loop_window},
      {"loop_window_growth", K::Double, &p.loop_window_growth},
      {"loop_max_window", K::Double, &p.loop_max_window},
      {"loop_angle_window", K::Double, &p.loop_angle_window},
      {"loop_min_score", K::Double, &p.loop_min_score},
      {"loop_min_inliers", K::Double, &p.loop_min_inliers},
      {"loop_sigma", K::Double, &p.loop_sigma},
      {"loop_max_chi2", K::Double, &p.loop_max_chi2},
  };
}

namespace {
SlamParam find(GraphSlamParams& params, const std::string& name) {
  for (const SlamParam& s : slamParams(params))
    if (s.name == name) return s;
  throw std::invalid_argument("no SLAM parameter '" + name + "'");
}

}  // namespace

void setSlamParam(GraphSlamParams& params, const std::string& name, double value) {
  const SlamParam s = find(params, name);
  switch (s.kind) {
    case SlamParam::Kind::Double:
      *static_cast<double*>(s.field) = value;
      return;
    case SlamParam::Kind::Int:
      if (value != std::floor(value) || std::abs(value) > 1e9)
        throw std::invalid_argument("SLAM parameter '" + name + "' takes a whole number, not " + std::to_string(value));
      *static_cast<int*>(s.field) = static_cast<int>(value);
      return;
    case SlamParam::Kind::Bool:
      if (value != 0.0 && value != 1.0)
        throw std::invalid_argument("SLAM parameter '" + name + "' takes true or false");
      *static_cast<bool*>(s.field) = value != 0.0;
      return;
  }
}

double slamParam(GraphSlamParams& params, const std::string& name) {
  const SlamParam s = find(params, name);
  switch (s.kind) {
    case SlamParam::Kind::Double: return *static_cast<double*>(s.field);
    case SlamParam::Kind::Int: return *static_cast<int*>(s.field);
    case SlamParam::Kind::Bool: return *static_cast<bool*>(s.field) ? 1.0 : 0.0;
  }
  return 0.0;
}

}  // namespace rugbot_mapping
