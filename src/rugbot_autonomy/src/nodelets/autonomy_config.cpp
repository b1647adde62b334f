// SPDX-License-Identifier: BSD-3-Clause
#include "autonomy_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_autonomy {

namespace {
/** Behaviour parameters from the behaviour's own namespace. */
class RosParameterSource : public ParameterSource {
 public:
  explicit RosParameterSource(const ros::NodeHandle& nh) : nh_(nh) {}
  double get(const std::string& key, double default_value) const override {
    double v = default_value;
    nh_.param(key, v, default_value);
    return v;
  }

 private:
  ros::NodeHandle nh_;
};

template <typename T>
void get(const ros::NodeHandle& nh, const std::string& key, T* value) {
  nh.param(key, *value, *value);
}
}  // namespace

AutonomyConfig readAutonomyConfig(const ros::NodeHandle& pnh) {
  AutonomyConfig c;
  FrontierPlannerParams& pl = c.exploration.planner;
  SearchCoverageParams& cov = c.exploration.coverage;
  CollisionGuardParams& g = c.guard;
  get(pnh, "rate", &c.rate);
  get(pnh, "stale_timeout", &c.executive.stale_timeout);
  get(pnh, "default_behaviour", &c.default_behaviour);
  get(pnh, "odom_frame", &c.odom_frame);
  get(pnh, "base_frame", &c.base_frame);
  get(pnh, "planner/period", &c.executive.planner_period);
  get(pnh, "planner/occupied_threshold", &pl.occupied_threshold);
  get(pnh, "planner/inscribed_radius", &pl.inscribed_radius);
  get(pnh, "planner/inflation_radius", &pl.inflation_radius);
  get(pnh, "planner/inflation_cost", &pl.inflation_cost);
  get(pnh, "planner/escape_radius", &pl.escape_radius);
  get(pnh, "planner/min_frontier_cells", &pl.min_frontier_cells);
  get(pnh, "planner/min_goal_distance", &pl.min_goal_distance);
  get(pnh, "planner/blacklist_radius", &pl.blacklist_radius);
  get(pnh, "planner/blacklist_time", &pl.blacklist_time);
  get(pnh, "planner/teammate_radius", &pl.teammate_radius);
  get(pnh, "planner/teammate_cost", &pl.teammate_cost);
  get(pnh, "planner/outside_area_cost", &pl.outside_area_cost);
  get(pnh, "planner/turn_cost", &pl.turn_cost);
  get(pnh, "planner/turn_clearance", &pl.turn_clearance);
  get(pnh, "planner/view_range", &pl.view_range);
  get(pnh, "search/enabled", &c.exploration.search);
  get(pnh, "search/range", &cov.range);
  get(pnh, "search/fov", &cov.fov);
  get(pnh, "search/footprint_radius", &cov.footprint_radius);
  get(pnh, "search/victim_radius", &cov.victim_radius);
  get(pnh, "guard/min_x", &g.min_x);
  get(pnh, "guard/max_x", &g.max_x);
  get(pnh, "guard/min_y", &g.min_y);
  get(pnh, "guard/max_y", &g.max_y);
  get(pnh, "guard/margin", &g.margin);
  get(pnh, "guard/horizon", &g.horizon);
  get(pnh, "guard/memory", &g.memory);
  get(pnh, "guard/memory_distance", &g.memory_distance);
  get(pnh, "guard/drift", &g.drift);
  get(pnh, "guard/relearn_distance", &g.relearn_distance);
  get(pnh, "guard/relearn_radius", &g.relearn_radius);
  get(pnh, "guard/relearn_speed", &g.relearn_speed);
  get(pnh, "guard/teammate_margin", &g.teammate_margin);
  get(pnh, "guard/victim_radius", &g.victim_radius);
  get(pnh, "guard/depth_cloud", &c.depth_cloud);
  get(pnh, "guard/depth_horizontal_fov", &c.depth_view.horizontal_fov);
  get(pnh, "guard/depth_vertical_fov", &c.depth_view.vertical_fov);
  get(pnh, "guard/depth_min_range", &c.depth_view.min_range);
  get(pnh, "guard/depth_hold", &g.depth_hold);
  get(pnh, "guard/view_tolerance", &g.view_tolerance);
  get(pnh, "guard/obstacle_min_height", &c.steep.min_height);
  get(pnh, "guard/obstacle_max_height", &c.steep.max_height);
  get(pnh, "guard/obstacle_min_rise", &c.steep.min_rise);
  get(pnh, "guard/obstacle_max_run", &c.steep.max_run);
  c.steep.validate();
  if (!(c.depth_view.horizontal_fov > 0.0 && c.depth_view.horizontal_fov < M_PI && c.depth_view.vertical_fov > 0.0 &&
        c.depth_view.vertical_fov < M_PI && c.depth_view.min_range >= 0.0))
    throw std::invalid_argument("guard/depth_horizontal_fov and depth_vertical_fov must be in (0, pi) rad, "
                                "depth_min_range >= 0 m");
  get(pnh, "teammate_frames", &c.teammate_frames);
  get(pnh, "teammate_maps", &c.teammate_maps);
  get(pnh, "search_area", &c.search_area);
  get(pnh, "search_area_frame", &c.search_area_frame);
  if (!c.search_area.empty() &&
      (c.search_area.size() != 4 || !(c.search_area[0] < c.search_area[2] && c.search_area[1] < c.search_area[3])))
    throw std::invalid_argument("search_area: [min_x, min_y, max_x, max_y] with min < max, or [] for none");
  get(pnh, "guard/stuck_after", &c.executive.stuck_after);
  get(pnh, "guard/map_wall_radius", &c.map_wall_radius);
  get(pnh, "track_width", &c.geometry.track_width);
  g.validate();
  if (!(c.map_wall_radius >= 0.0)) throw std::invalid_argument("guard/map_wall_radius must be >= 0 m (0: off)");
  if (!(c.geometry.track_width > 0.0)) throw std::invalid_argument("track_width must be > 0 m");
  if (!(c.rate > 0.0 && c.rate <= 100.0)) throw std::invalid_argument("rate must be in (0, 100] Hz");
  c.exploration.victim_radius = g.victim_radius;
  c.executive.body_half_width = std::max(-g.min_y, g.max_y);
  c.executive.validate();
  c.exploration.validate();
  return c;
}

std::unique_ptr<BehaviourSelector> loadBehaviours(const ros::NodeHandle& pnh, const std::string& default_name,
                                                  pluginlib::ClassLoader<Behaviour>* loader,
                                                  std::vector<boost::shared_ptr<Behaviour>>* behaviours,
                                                  std::vector<std::string>* names) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("behaviours", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      list.size() == 0)
    throw std::invalid_argument(pnh.resolveName("behaviours") +
                                " must be a list of {name: ..., type: ...}");
  std::vector<Behaviour*> raw;
  Behaviour* fallback = nullptr;
  for (int i = 0; i < list.size(); ++i) {
    XmlRpc::XmlRpcValue& entry = list[i];
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember("name") ||
        !entry.hasMember("type"))
      throw std::invalid_argument("behaviours[" + std::to_string(i) + "] needs a name and a type");
    const std::string name = static_cast<std::string>(entry["name"]);
    const std::string type = static_cast<std::string>(entry["type"]);
    boost::shared_ptr<Behaviour> b;
    try {
      b = loader->createInstance(type);
    } catch (const pluginlib::PluginlibException& e) {
      throw std::invalid_argument("behaviour " + name + ": cannot load type " + type + ": " + e.what());
    }
    // Inside a nodelet "~" is the manager's namespace; the behaviour's own is below ours.
    b->initialize(name, RosParameterSource(ros::NodeHandle(pnh, name)));
    behaviours->push_back(b);
    names->push_back(name);
    raw.push_back(b.get());
    if (name == default_name) fallback = b.get();
  }
  if (!fallback) throw std::invalid_argument("default_behaviour " + default_name + " is not in the list");
  SelectorParams sp;
  get(pnh, "last_repeat_priority", &sp.last_repeat_priority);
  return std::make_unique<BehaviourSelector>(sp, raw, fallback);
}

}  // namespace rugbot_autonomy
