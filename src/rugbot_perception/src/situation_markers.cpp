// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/situation_markers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rugbot_perception {
namespace {

/** Green at 0 through yellow to red at 1; more opaque the more severe. */
std_msgs::ColorRGBA severityColour(double s) {
  s = std::clamp(std::isfinite(s) ? s : 1.0, 0.0, 1.0);
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(std::min(1.0, 2.0 * s));
  c.g = static_cast<float>(std::min(1.0, 2.0 * (1.0 - s)));
  c.b = 0.1f;
  c.a = static_cast<float>(0.25 + 0.5 * s);
  return c;
}

visualization_msgs::Marker base(const std_msgs::Header& header, const char* ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

visualization_msgs::Marker fan(const std_msgs::Header& header, int id, const Fan& f, double severity) {
  visualization_msgs::Marker m = base(header, "obstacle", id, visualization_msgs::Marker::TRIANGLE_LIST);
  m.color = severityColour(severity);
  constexpr int kSteps = 16;
  const double z = 0.01;  // just above the floor, under the scans
  for (int i = 0; i < kSteps; ++i) {
    const double a0 = f.angle_min + (f.angle_max - f.angle_min) * i / kSteps;
    const double a1 = f.angle_min + (f.angle_max - f.angle_min) * (i + 1) / kSteps;
    geometry_msgs::Point c, p0, p1;
    c.x = f.x, c.y = f.y, c.z = z;
    p0.x = f.x + f.radius * std::cos(a0), p0.y = f.y + f.radius * std::sin(a0), p0.z = z;
    p1.x = f.x + f.radius * std::cos(a1), p1.y = f.y + f.radius * std::sin(a1), p1.z = z;
    m.points.insert(m.points.end(), {c, p0, p1});
  }
  return m;
}

visualization_msgs::Marker strip(const std_msgs::Header& header, int id, const Strip& s, double severity) {
  visualization_msgs::Marker m = base(header, "ditch", id, visualization_msgs::Marker::CUBE);
  m.color = severityColour(severity);
  m.pose.position.x = s.x;
  m.pose.position.y = 0.5 * (s.y_min + s.y_max);
  m.pose.position.z = 0.015;
  m.scale.x = 0.06;
  m.scale.y = std::max(0.01, s.y_max - s.y_min);
  m.scale.z = 0.01;
  return m;
}

}  // namespace

visualization_msgs::MarkerArray situationMarkers(const Situation& s, const SituationLayout& layout,
                                                 const std_msgs::Header& header) {
  visualization_msgs::MarkerArray out;
  const FlagState& obstacle = s[Flag::kObstacle];
  const FlagState& ditch = s[Flag::kDitch];
  out.markers.push_back(fan(header, 0, layout.obstacle_right, obstacle[Direction::kRight]));
  out.markers.push_back(fan(header, 1, layout.obstacle_front, obstacle[Direction::kFront]));
  out.markers.push_back(fan(header, 2, layout.obstacle_left, obstacle[Direction::kLeft]));
  out.markers.push_back(strip(header, 0, layout.ditch_right, ditch[Direction::kRight]));
  out.markers.push_back(strip(header, 1, layout.ditch_front, ditch[Direction::kFront]));
  out.markers.push_back(strip(header, 2, layout.ditch_left, ditch[Direction::kLeft]));

  visualization_msgs::Marker text = base(header, "flags", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  text.pose.position.z = 0.8;
  text.scale.z = 0.08;
  text.color.r = text.color.g = text.color.b = text.color.a = 1.0f;
  for (std::size_t i = 0; i < kNumFlags; ++i) {
    if (!s.flags[i].set) continue;
    char line[64];
    std::snprintf(line, sizeof(line), "%s%s %.2f", text.text.empty() ? "" : "\n", flagName(static_cast<Flag>(i)),
                  s.flags[i].severity);
    text.text += line;
  }
  if (text.text.empty()) text.text = "clear";
  out.markers.push_back(text);
  return out;
}

}  // namespace rugbot_perception
