// SPDX-License-Identifier: BSD-3-Clause
// The paper's autonomy thread: on every Situation it scores the behaviours, runs the winner and
// sends its track command; the operator starts and stops it, and teleop takes over at once. The
// motion planner thread plans to frontiers on the occupancy grid beside it (paper Fig. 7).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pcl_conversions/pcl_conversions.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/AutonomyState.h>
#include <rugbot_msgs/AutonomyTrace.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <rugbot_msgs/VictimArray.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2/utils.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/behaviour_selector.h"
#include "rugbot_autonomy/collision_guard.h"
#include "rugbot_autonomy/frontier_planner.h"
#include "rugbot_autonomy/search_coverage.h"
#include "rugbot_autonomy/shared_map.h"
#include "rugbot_autonomy/supervisor.h"
#include "rugbot_perception/cloud_conversions.h"
#include "rugbot_perception/cloud_filter.h"
#include "rugbot_perception/conversions.h"
#include "rugbot_perception/steep_obstacles.h"
#include "msg_conversions.h"

namespace rugbot_autonomy {

using rugbot_common::guarded;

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

/** A planar rigid transform: p_parent = T * p_child. */
struct Transform2D {
  double x = 0.0, y = 0.0, yaw = 0.0;
  Pose2D apply(const Pose2D& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2D{x + c * p.x - s * p.y, y + s * p.x + c * p.y, normalizeAngle(yaw + p.yaw)};
  }
  Transform2D inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Transform2D{-(c * x + s * y), s * x - c * y, -yaw};
  }
};
}  // namespace

class AutonomyNodelet : public nodelet::Nodelet, public PlanFeedback {
 public:
  AutonomyNodelet() : loader_("rugbot_autonomy", "rugbot_autonomy::Behaviour") {}
  ~AutonomyNodelet() override {
    {
      std::lock_guard<std::mutex> lock(planner_mutex_);
      shutting_down_ = true;
    }
    planner_cv_.notify_all();
    if (planner_thread_.joinable()) planner_thread_.join();
    timer_.stop();
    selector_.reset();
    behaviours_.clear();  // before loader_ unloads their libraries
  }

  /** PlanFeedback: a goal the Motion Planner could not reach (called inside a cycle). */
  void goalFailed(const Pose2D& goal_in_odom) override;
  /** PlanFeedback: a view goal the robot has looked into its pocket from (inside a cycle). */
  void goalViewed(const Pose2D& goal_in_odom) override;

 private:
  void onInit() override;
  void readParameters(const ros::NodeHandle& pnh, std::string* default_name);
  void loadBehaviours(const ros::NodeHandle& pnh, const std::string& default_name);
  void situationCb(const rugbot_msgs::Situation::ConstPtr& msg);
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  /** A depth cloud: its steep obstacle points (what lies below the laser) go to the guard. */
  void depthCb(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void victimsCb(const rugbot_msgs::VictimArray::ConstPtr& msg);
  /** The found victims (not rejected) in the odometry frame now (if tf places their map). */
  std::vector<rugbot_perception::Point3> victimPositions() const;
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void mapCb(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);
  /** The names of the Situation's flags set now; under mutex_. */
  std::vector<std::string> flagsSet() const;
  bool startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  /** The state for `mode` now, published at once by stop and teleop; the caller holds mutex_. */
  rugbot_msgs::AutonomyState::Ptr stateNow(std::uint8_t mode) const;
  void watchdog(const ros::TimerEvent& e);
  /** One cycle of selection at `now`; the callers guard it. */
  void cycle(const ros::Time& now);
  /** The teammates' poses in the odometry frame now (those tf knows). */
  std::vector<Pose2D> teammatePoses() const;
  /** The operator's search area in `frame`, if one is set and tf places it. */
  bool searchArea(const std::string& frame, SearchArea* area) const;
  /** `grid` (in `frame`) with its unknown cells filled from the teammates' maps tf can place. */
  GridMap teamMap(const GridMap& grid, const std::string& frame);
  void publishCommand(const TrackCommand& cmd, const ros::Time& stamp);
  void plannerLoop();

  // ROS communication
  ros::Subscriber situation_sub_, scan_sub_, odom_sub_, map_sub_, teleop_sub_, depth_sub_, victims_sub_;
  ros::Publisher cmd_pub_, state_pub_, trace_pub_, path_pub_, guard_pub_, searched_pub_;
  double guard_published_ = -1e300;  ///< when autonomy/guard_points was last sent [s]
  ros::ServiceServer start_srv_, stop_srv_;
  ros::Timer timer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  // Parameters
  double rate_ = 10.0, stale_timeout_ = 0.5, planner_period_ = 3.0;
  std::string odom_frame_ = "odom", base_frame_ = "base_link";
  FrontierPlannerParams planner_params_;
  bool search_ = false;  ///< the planner also goes where the victim cameras have not looked
  SearchCoverageParams search_params_;
  CollisionGuardParams guard_params_;
  std::string depth_cloud_;  ///< the guard's depth camera topic, "" for none
  DepthView depth_view_;     ///< its field of view; the pose is filled per cloud
  rugbot_perception::SteepObstacleParams steep_params_;
  std::unique_ptr<rugbot_perception::CloudFilter> depth_filter_;  ///< depth callback only
  Eigen::Isometry3f depth_mount_ = Eigen::Isometry3f::Identity();
  bool have_depth_mount_ = false;  ///< depth callback only
  TrackGeometry geometry_;
  double guard_stuck_after_ = 2.0;  ///< [s] blocked by the guard this long raises Stuck
  /// [m] the map's walls within this of the robot are the guard's too (0: off): its reach (1.1 m)
  /// plus what the robot drives between two maps (1 Hz), with room
  double map_wall_radius_ = 2.5;
  std::vector<std::string> teammate_frames_;  ///< other robots' base frames, for the guard and planner
  std::vector<Pose2D> teammate_trail_;        ///< where they have been (odom frame), 0.5 m apart; planner thread
  std::optional<Pose2D> logged_goal_;         ///< the last goal logged (map frame); planner thread
  std::vector<ros::Subscriber> teammate_map_subs_;
  std::vector<double> search_area_;  ///< [min_x, min_y, max_x, max_y] in search_area_frame_, or empty
  std::string search_area_frame_;    ///< default: the map's frame
  std::map<std::string, nav_msgs::OccupancyGrid::ConstPtr> teammate_maps_;  ///< by topic, under planner_mutex_

  // Processing state, guarded by mutex_ for the planner thread. The callbacks (sensors, services,
  // teleop, the watchdog) are all on the nodelet's single-threaded queue, which runs one at a time:
  // a stop or a take-over comes before a cycle or after it, never between its decision and its
  // command. Moved to getMTNodeHandle(), they would need the command published under the lock.
  std::mutex mutex_;
  pluginlib::ClassLoader<Behaviour> loader_;
  std::vector<boost::shared_ptr<Behaviour>> behaviours_;
  std::vector<std::string> behaviour_names_;
  std::unique_ptr<BehaviourSelector> selector_;
  std::unique_ptr<Supervisor> supervisor_;
  rugbot_perception::Situation situation_;
  rugbot_perception::LaserScan scan_;
  bool have_scan_ = false, have_pose_ = false;
  std::atomic<bool> have_mount_{false};  // read outside mutex_ by the scan callback
  Pose2D laser_mount_;
  double last_situation_ = -1e300, last_scan_ = -1e300, last_cycle_ = -1e300;
  double planner_due_ = 0.0;  ///< when the PlannerTimer flag is next raised [s]
  Pose2D pose_;
  Trail trail_;
  std::vector<Pose2D> views_;  ///< camera poses (odometry) since the planner last took them
  Pose2D last_view_;
  rugbot_msgs::VictimArray::ConstPtr victims_;  ///< the tracker's latest list
  std::unique_ptr<CollisionGuard> guard_;
  double blocked_since_ = -1.0;  ///< when the guard started to let nothing move; < 0: it does not
  Plan plan_;  ///< the planner thread's latest, copied in under planner_mutex_
  std::string help_;

  // The motion planner thread's state, guarded by planner_mutex_
  std::mutex planner_mutex_;
  std::condition_variable planner_cv_;
  std::thread planner_thread_;
  bool shutting_down_ = false;
  nav_msgs::OccupancyGrid::ConstPtr pending_map_;
  std::unique_ptr<FrontierPlanner> planner_;
  std::unique_ptr<SearchCoverage> coverage_;  ///< planner thread only
  Plan latest_plan_;
  Transform2D odom_from_map_;  ///< of the latest plan
};

void AutonomyNodelet::readParameters(const ros::NodeHandle& pnh, std::string* default_name) {
  pnh.param("rate", rate_, rate_);
  pnh.param("stale_timeout", stale_timeout_, stale_timeout_);
  pnh.param("default_behaviour", *default_name, *default_name);
  pnh.param("odom_frame", odom_frame_, odom_frame_);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("planner/period", planner_period_, planner_period_);
  pnh.param("planner/occupied_threshold", planner_params_.occupied_threshold, planner_params_.occupied_threshold);
  pnh.param("planner/inscribed_radius", planner_params_.inscribed_radius, planner_params_.inscribed_radius);
  pnh.param("planner/inflation_radius", planner_params_.inflation_radius, planner_params_.inflation_radius);
  pnh.param("planner/inflation_cost", planner_params_.inflation_cost, planner_params_.inflation_cost);
  pnh.param("planner/escape_radius", planner_params_.escape_radius, planner_params_.escape_radius);
  pnh.param("planner/min_frontier_cells", planner_params_.min_frontier_cells, planner_params_.min_frontier_cells);
  pnh.param("planner/min_goal_distance", planner_params_.min_goal_distance, planner_params_.min_goal_distance);
  pnh.param("planner/blacklist_radius", planner_params_.blacklist_radius, planner_params_.blacklist_radius);
  pnh.param("planner/blacklist_time", planner_params_.blacklist_time, planner_params_.blacklist_time);
  pnh.param("planner/teammate_radius", planner_params_.teammate_radius, planner_params_.teammate_radius);
  pnh.param("planner/teammate_cost", planner_params_.teammate_cost, planner_params_.teammate_cost);
  pnh.param("planner/outside_area_cost", planner_params_.outside_area_cost, planner_params_.outside_area_cost);
  pnh.param("planner/turn_cost", planner_params_.turn_cost, planner_params_.turn_cost);
  pnh.param("planner/turn_clearance", planner_params_.turn_clearance, planner_params_.turn_clearance);
  pnh.param("planner/view_range", planner_params_.view_range, planner_params_.view_range);
  pnh.param("search/enabled", search_, search_);
  pnh.param("search/range", search_params_.range, search_params_.range);
  pnh.param("search/fov", search_params_.fov, search_params_.fov);
  pnh.param("search/footprint_radius", search_params_.footprint_radius, search_params_.footprint_radius);
  pnh.param("search/victim_radius", search_params_.victim_radius, search_params_.victim_radius);
  search_params_.occupied_threshold = planner_params_.occupied_threshold;
  search_params_.validate();
  pnh.param("guard/min_x", guard_params_.min_x, guard_params_.min_x);
  pnh.param("guard/max_x", guard_params_.max_x, guard_params_.max_x);
  pnh.param("guard/min_y", guard_params_.min_y, guard_params_.min_y);
  pnh.param("guard/max_y", guard_params_.max_y, guard_params_.max_y);
  pnh.param("guard/margin", guard_params_.margin, guard_params_.margin);
  pnh.param("guard/horizon", guard_params_.horizon, guard_params_.horizon);
  pnh.param("guard/memory", guard_params_.memory, guard_params_.memory);
  pnh.param("guard/memory_distance", guard_params_.memory_distance, guard_params_.memory_distance);
  pnh.param("guard/drift", guard_params_.drift, guard_params_.drift);
  pnh.param("guard/relearn_distance", guard_params_.relearn_distance, guard_params_.relearn_distance);
  pnh.param("guard/relearn_radius", guard_params_.relearn_radius, guard_params_.relearn_radius);
  pnh.param("guard/relearn_speed", guard_params_.relearn_speed, guard_params_.relearn_speed);
  pnh.param("guard/teammate_margin", guard_params_.teammate_margin, guard_params_.teammate_margin);
  pnh.param("guard/victim_radius", guard_params_.victim_radius, guard_params_.victim_radius);
  pnh.param("guard/depth_cloud", depth_cloud_, depth_cloud_);
  pnh.param("guard/depth_horizontal_fov", depth_view_.horizontal_fov, depth_view_.horizontal_fov);
  pnh.param("guard/depth_vertical_fov", depth_view_.vertical_fov, depth_view_.vertical_fov);
  pnh.param("guard/depth_min_range", depth_view_.min_range, depth_view_.min_range);
  pnh.param("guard/depth_hold", guard_params_.depth_hold, guard_params_.depth_hold);
  pnh.param("guard/obstacle_min_height", steep_params_.min_height, steep_params_.min_height);
  pnh.param("guard/obstacle_max_height", steep_params_.max_height, steep_params_.max_height);
  pnh.param("guard/obstacle_min_rise", steep_params_.min_rise, steep_params_.min_rise);
  pnh.param("guard/obstacle_max_run", steep_params_.max_run, steep_params_.max_run);
  steep_params_.validate();
  if (!(depth_view_.horizontal_fov > 0.0 && depth_view_.horizontal_fov < M_PI && depth_view_.vertical_fov > 0.0 &&
        depth_view_.vertical_fov < M_PI && depth_view_.min_range >= 0.0))
    throw std::invalid_argument("guard/depth_horizontal_fov and depth_vertical_fov must be in (0, pi) rad, "
                                "depth_min_range >= 0 m");
  {
    // The depth camera's flying pixels and the robot's own flippers go before steepness is judged;
    // the organised layout stays, for the walk down each column.
    rugbot_perception::CloudFilterParams fp;
    fp.max_range = 2.0 * guard_params_.max_range;
    fp.keep_organised = true;
    depth_filter_ = std::make_unique<rugbot_perception::CloudFilter>(fp);
  }
  pnh.param("teammate_frames", teammate_frames_, teammate_frames_);
  pnh.param("search_area", search_area_, search_area_);
  pnh.param("search_area_frame", search_area_frame_, search_area_frame_);
  if (!search_area_.empty() &&
      (search_area_.size() != 4 || !(search_area_[0] < search_area_[2] && search_area_[1] < search_area_[3])))
    throw std::invalid_argument("search_area: [min_x, min_y, max_x, max_y] with min < max, or [] for none");
  pnh.param("guard/stuck_after", guard_stuck_after_, guard_stuck_after_);
  pnh.param("guard/map_wall_radius", map_wall_radius_, map_wall_radius_);
  pnh.param("track_width", geometry_.track_width, geometry_.track_width);
  guard_params_.validate();
  if (!(guard_stuck_after_ > 0.0)) throw std::invalid_argument("guard/stuck_after must be > 0 s");
  if (!(map_wall_radius_ >= 0.0)) throw std::invalid_argument("guard/map_wall_radius must be >= 0 m (0: off)");
  if (!(geometry_.track_width > 0.0)) throw std::invalid_argument("track_width must be > 0 m");
  if (!(rate_ > 0.0 && rate_ <= 100.0)) throw std::invalid_argument("rate must be in (0, 100] Hz");
  if (!(planner_period_ > 0.0)) throw std::invalid_argument("planner/period must be > 0 s");
  planner_params_.validate();
}

void AutonomyNodelet::loadBehaviours(const ros::NodeHandle& pnh, const std::string& default_name) {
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
      b = loader_.createInstance(type);
    } catch (const pluginlib::PluginlibException& e) {
      throw std::invalid_argument("behaviour " + name + ": cannot load type " + type + ": " + e.what());
    }
    // Inside a nodelet "~" is the manager's namespace; the behaviour's own is below ours.
    b->initialize(name, RosParameterSource(ros::NodeHandle(pnh, name)));
    behaviours_.push_back(b);
    behaviour_names_.push_back(name);
    raw.push_back(b.get());
    if (name == default_name) fallback = b.get();
  }
  if (!fallback) throw std::invalid_argument("default_behaviour " + default_name + " is not in the list");
  SelectorParams sp;
  pnh.param("last_repeat_priority", sp.last_repeat_priority, sp.last_repeat_priority);
  selector_ = std::make_unique<BehaviourSelector>(sp, raw, fallback);
}

void AutonomyNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  std::string default_name = "obstacle_avoidance";
  try {
    readParameters(pnh, &default_name);
    supervisor_ = std::make_unique<Supervisor>(stale_timeout_);
    planner_ = std::make_unique<FrontierPlanner>(planner_params_);
    if (search_) coverage_ = std::make_unique<SearchCoverage>(search_params_);
    guard_ = std::make_unique<CollisionGuard>(guard_params_, geometry_);
    loadBehaviours(pnh, default_name);
  } catch (const std::exception& e) {
    NODELET_FATAL("autonomy: bad configuration in %s: %s; autonomy is unavailable",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  cmd_pub_ = nh.advertise<rugbot_msgs::TrackCommand>("track_cmd", 1);
  state_pub_ = nh.advertise<rugbot_msgs::AutonomyState>("autonomy/state", 1, /*latch=*/true);
  trace_pub_ = nh.advertise<rugbot_msgs::AutonomyTrace>("autonomy/trace", 10);
  path_pub_ = nh.advertise<nav_msgs::Path>("autonomy/plan", 1, /*latch=*/true);
  guard_pub_ = nh.advertise<sensor_msgs::PointCloud2>("autonomy/guard_points", 1);
  searched_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("autonomy/searched", 1);
  situation_sub_ = nh.subscribe<rugbot_msgs::Situation>(
      "situation", 1, guarded("autonomy: situation", &AutonomyNodelet::situationCb, this), ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  scan_sub_ = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_front", 1, guarded("autonomy: scan_front", &AutonomyNodelet::scanCb, this));
  odom_sub_ = nh.subscribe<nav_msgs::Odometry>("odom", 5, guarded("autonomy: odom", &AutonomyNodelet::odomCb, this));
  map_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>("map", 1, guarded("autonomy: map", &AutonomyNodelet::mapCb, this));
  teleop_sub_ = nh.subscribe<rugbot_msgs::TrackCommand>(
      "teleop/track_cmd", 1, guarded("autonomy: teleop/track_cmd", &AutonomyNodelet::teleopCb, this));
  if (guard_params_.victim_radius > 0.0)
    victims_sub_ = nh.subscribe<rugbot_msgs::VictimArray>(
        "victims", 1, guarded("autonomy: victims", &AutonomyNodelet::victimsCb, this));
  if (!depth_cloud_.empty())
    depth_sub_ = nh.subscribe<sensor_msgs::PointCloud2>(
        depth_cloud_, 1, guarded("autonomy: " + depth_cloud_, &AutonomyNodelet::depthCb, this));
  // The teammates' maps: a frontier one of them has mapped past is explored (their maps decide
  // frontiers only; the way is planned on this robot's own map).
  std::vector<std::string> teammate_maps;
  pnh.param("teammate_maps", teammate_maps, teammate_maps);
  for (const std::string& topic : teammate_maps)
    teammate_map_subs_.push_back(nh.subscribe<nav_msgs::OccupancyGrid>(
        topic, 1, guarded("autonomy: " + topic, [this, topic](const nav_msgs::OccupancyGrid::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(planner_mutex_);
          teammate_maps_[topic] = m;
        })));
  start_srv_ = nh.advertiseService("autonomy/start", &AutonomyNodelet::startCb, this);
  stop_srv_ = nh.advertiseService("autonomy/stop", &AutonomyNodelet::stopCb, this);
  // Cycles run on each Situation; the watchdog runs them when Situations stop coming, so stale
  // data still brings the robot to a stop.
  timer_ = nh.createTimer(ros::Duration(1.0 / rate_), guarded("autonomy: cycle", &AutonomyNodelet::watchdog, this));
  planner_thread_ = std::thread(&AutonomyNodelet::plannerLoop, this);
  NODELET_INFO("autonomy: %zu behaviours loaded, stopped until autonomy/start", behaviours_.size());
}

void AutonomyNodelet::situationCb(const rugbot_msgs::Situation::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    situation_ = rugbot_perception::fromMsg(*msg);
    last_situation_ = now.toSec();
  }
  cycle(now);
}

void AutonomyNodelet::scanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  if (!have_mount_) {
    // The laser's mount, once, from the URDF through tf: turns in place check their sweep with it.
    try {
      const auto t = tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0));
      std::lock_guard<std::mutex> lock(mutex_);
      laser_mount_ = poseOf(t);
      have_mount_ = true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: no tf %s <- %s yet: %s", base_frame_.c_str(), msg->header.frame_id.c_str(), e.what());
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  scan_ = rugbot_perception::fromMsg(*msg);
  have_scan_ = true;
  if (have_pose_ && have_mount_) {
    const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
    const Pose2D laser{pose_.x + c * laser_mount_.x - s * laser_mount_.y, pose_.y + s * laser_mount_.x + c * laser_mount_.y,
                       normalizeAngle(pose_.yaw + laser_mount_.yaw)};
    guard_->addScan(scan_, laser, msg->header.stamp.toSec());
  }
  last_scan_ = ros::Time::now().toSec();
}

void AutonomyNodelet::depthCb(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  const std::string problem = rugbot_perception::cloudProblem(*msg);
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "autonomy: %s refused: %s", depth_cloud_.c_str(), problem.c_str());
    return;
  }
  if (!have_depth_mount_) {
    try {
      depth_mount_ = tf2::transformToEigen(tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0)))
                         .cast<float>();
      have_depth_mount_ = true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: no tf %s <- %s yet: %s", base_frame_.c_str(), msg->header.frame_id.c_str(),
                            e.what());
      return;
    }
  }
  // Outside the lock: filtered in base_link (flying pixels and the body gone), then steepness.
  pcl::PointCloud<pcl::PointXYZ> in, filtered;
  pcl::fromROSMsg(*msg, in);
  depth_filter_->filter(in, depth_mount_, depth_mount_, &filtered);
  std::vector<rugbot_perception::Point3> pts(filtered.size());
  for (std::size_t i = 0; i < filtered.size(); ++i) pts[i] = {filtered[i].x, filtered[i].y, filtered[i].z};
  pts = rugbot_perception::steepObstacles(pts, static_cast<int>(filtered.width), static_cast<int>(filtered.height),
                                          steep_params_);
  const Eigen::Vector3f mount = depth_mount_.translation();
  const Eigen::Vector3f axis = depth_mount_.linear().col(0);  // the optical axis in base_link
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_pose_) return;
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  for (rugbot_perception::Point3& p : pts) p = {pose_.x + c * p.x - s * p.y, pose_.y + s * p.x + c * p.y, p.z};
  DepthView view = depth_view_;
  view.pose = Pose2D{pose_.x + c * mount.x() - s * mount.y(), pose_.y + s * mount.x() + c * mount.y(),
                     normalizeAngle(pose_.yaw + std::atan2(axis.y(), axis.x()))};
  view.z = mount.z();
  view.pitch = -std::atan2(axis.z(), std::hypot(axis.x(), axis.y()));
  guard_->addObstacles(pts, view, msg->header.stamp.toSec());
}

void AutonomyNodelet::victimsCb(const rugbot_msgs::VictimArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  victims_ = msg;
}

std::vector<rugbot_perception::Point3> AutonomyNodelet::victimPositions() const {
  std::vector<rugbot_perception::Point3> out;
  if (!victims_ || victims_->victims.empty()) return out;
  geometry_msgs::TransformStamped t;
  try {
    t = tf_buffer_->lookupTransform(odom_frame_, victims_->header.frame_id, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "autonomy: victims not placed (%s); the guard does not see them", e.what());
    return out;
  }
  const Pose2D odom_from_victims = poseOf(t);
  const double c = std::cos(odom_from_victims.yaw), s = std::sin(odom_from_victims.yaw);
  for (const rugbot_msgs::Victim& v : victims_->victims) {
    if (v.state == rugbot_msgs::Victim::DISCARDED) continue;  // the operator said it is no one
    out.push_back(rugbot_perception::Point3{odom_from_victims.x + c * v.position.x - s * v.position.y,
                                            odom_from_victims.y + s * v.position.x + c * v.position.y,
                                            v.position.z});
  }
  return out;
}

void AutonomyNodelet::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  pose_.x = msg->pose.pose.position.x;
  pose_.y = msg->pose.pose.position.y;
  pose_.yaw = tf2::getYaw(msg->pose.pose.orientation);
  have_pose_ = true;
  trail_.add(pose_);
  if (!search_) return;
  // A camera pose every few degrees or centimetres is enough for the coverage at its range.
  if (views_.empty() || std::hypot(pose_.x - last_view_.x, pose_.y - last_view_.y) > 0.05 ||
      std::abs(normalizeAngle(pose_.yaw - last_view_.yaw)) > 0.05) {
    if (views_.size() < 10000) views_.push_back(pose_);  // a planner that is not running takes none
    last_view_ = pose_;
  }
}

void AutonomyNodelet::mapCb(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    pending_map_ = msg;
  }
  planner_cv_.notify_one();
}

void AutonomyNodelet::plannerLoop() {
  while (true) {
    nav_msgs::OccupancyGrid::ConstPtr map;
    {
      std::unique_lock<std::mutex> lock(planner_mutex_);
      planner_cv_.wait(lock, [&] { return shutting_down_ || pending_map_; });
      if (shutting_down_) return;
      map.swap(pending_map_);
    }
    try {
      // The robot in the grid's frame: odometry pose moved by odom <- map.
      Transform2D odom_from_map;
      if (map->header.frame_id != odom_frame_) {
        const auto t = tf_buffer_->lookupTransform(odom_frame_, map->header.frame_id, ros::Time(0));
        odom_from_map = Transform2D{t.transform.translation.x, t.transform.translation.y,
                                    tf2::getYaw(t.transform.rotation)};
      }
      Pose2D robot;
      std::vector<Pose2D> views;
      std::vector<rugbot_perception::Point3> victims, below;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!have_pose_) continue;
        robot = odom_from_map.inverse().apply(pose_);
        views.swap(views_);
        victims = victimPositions();
        below = guard_->depthObstacles();
      }
      // What the guard keeps the body off and the map does not show is planned around, as
      // costmap_2d's obstacle layer does: a path through a found victim, or a body below the
      // lasers, ends with the guard holding the robot in front of it, again and again.
      GridMap grid = gridOf(*map);
      const Transform2D map_from_odom = odom_from_map.inverse();
      // The map's walls near the robot, for the guard: its own memory of the blind side ends with
      // travel, and Back Off reverses into it. Taken before the victims are stamped in (the guard
      // keeps them off itself).
      std::vector<rugbot_perception::Point3> walls;
      if (map_wall_radius_ > 0.0)
        forEachOccupiedWithin(grid, robot.x, robot.y, map_wall_radius_, planner_params_.occupied_threshold,
                              [&](double x, double y) {
                                const Pose2D w = odom_from_map.apply(Pose2D{x, y, 0.0});
                                walls.push_back(rugbot_perception::Point3{w.x, w.y, 0.0});
                              });
      {
        std::lock_guard<std::mutex> lock(mutex_);
        guard_->setMapWalls(walls);
      }
      // The cameras look over a lying victim (0.25 m high, the thermal camera 0.30 m up): they
      // see the map as the lasers made it, before the victims are stamped in. Seen through the
      // stamped map, the floor behind victim 2 was never looked at, and the robot kept going back.
      if (coverage_) {
        for (const Pose2D& v : views) coverage_->look(grid, map_from_odom.apply(v));
        coverage_->look(grid, robot);
      }
      for (const auto& v : victims) {
        const Pose2D p = map_from_odom.apply(Pose2D{v.x, v.y, 0.0});
        fillDisc(&grid, p.x, p.y, guard_params_.victim_radius, 100);
      }
      for (const auto& b : below) {
        const Pose2D p = map_from_odom.apply(Pose2D{b.x, b.y, 0.0});
        fillDisc(&grid, p.x, p.y, 0.0, 100);
      }
      // Where the teammates are and have been: what they drove past is explored already.
      std::vector<Pose2D> teammates = teammatePoses();
      for (const Pose2D& m : teammates) {
        const bool known = std::any_of(teammate_trail_.begin(), teammate_trail_.end(),
                                       [&m](const Pose2D& t) { return std::hypot(t.x - m.x, t.y - m.y) < 0.5; });
        if (!known) teammate_trail_.push_back(m);
      }
      teammates = teammate_trail_;
      for (Pose2D& m : teammates) m = odom_from_map.inverse().apply(m);
      FrontierPlan fp;
      {
        std::lock_guard<std::mutex> lock(planner_mutex_);
        GridMap known = teammate_maps_.empty() ? GridMap{} : teamMap(grid, map->header.frame_id);
        // What the victim cameras have not looked at is unexplored too.
        if (coverage_) known = coverage_->mask(grid, teammate_maps_.empty() ? grid : known);
        const bool has_known = coverage_ || !teammate_maps_.empty();
        SearchArea area;
        const bool has_area = searchArea(map->header.frame_id, &area);
        fp = planner_->plan(grid, robot, ros::Time::now().toSec(), teammates,
                            has_known ? &known : nullptr, has_area ? &area : nullptr);
        odom_from_map_ = odom_from_map;
        // What the planner takes as explored: the map, with the free cells the cameras have not
        // looked at unknown, and the victims and depth obstacles it plans around.
        if (coverage_ && searched_pub_.getNumSubscribers() > 0) searched_pub_.publish(gridMsg(known, map->header));
      }
      if (!fp.found && coverage_ && fp.frontiers == 0) {
        // All looked at: a victim the detectors missed once (a still body, a view cut short)
        // may be found the next time, so the search starts over. (Not on a map just begun,
        // whose few cells have no reachable frontier yet.)
        const auto free = std::count_if(grid.cells.begin(), grid.cells.end(), [&](int8_t c) {
          return c >= 0 && c < planner_params_.occupied_threshold;
        });
        if (free > 0 && coverage_->cells() >= static_cast<std::size_t>(free) / 2) {
          NODELET_INFO("autonomy: the cameras have looked at all of the map the robot can reach (%zu of %ld "
                       "free cells); searching it again", coverage_->cells(), static_cast<long>(free));
          coverage_->clear();
          std::lock_guard<std::mutex> lock(planner_mutex_);
          planner_->forgetLooks();
        }
      }
      Plan plan;
      plan.valid = fp.found;
      plan.stamp = ros::Time::now().toSec();
      plan.goal = odom_from_map.apply(fp.goal);
      if (fp.face) plan.face = normalizeAngle(odom_from_map.yaw + *fp.face);
      nav_msgs::Path path;
      path.header.stamp = ros::Time::now();
      path.header.frame_id = odom_frame_;
      for (const Pose2D& p : fp.path) {
        plan.path.push_back(odom_from_map.apply(p));
        geometry_msgs::PoseStamped ps;
        ps.header = path.header;
        ps.pose.position.x = plan.path.back().x;
        ps.pose.position.y = plan.path.back().y;
        ps.pose.orientation.w = 1.0;
        path.poses.push_back(ps);
      }
      if (!fp.found)
        NODELET_INFO_THROTTLE(10.0, "autonomy: no frontier to explore (%d reachable, %d blacklisted)",
                              fp.frontiers, fp.blacklisted);
      // A goal a metre or more from the last one logged is a new goal: the log tells what the
      // search went for, and when.
      if (fp.found && (!logged_goal_ || std::hypot(fp.goal.x - logged_goal_->x, fp.goal.y - logged_goal_->y) > 1.0)) {
        if (fp.face)
          NODELET_INFO("autonomy: goal (%.2f, %.2f) in %s, cost %.1f: a view into a pocket no path reaches, facing "
                       "%.0f deg",
                       fp.goal.x, fp.goal.y, map->header.frame_id.c_str(), fp.cost, *fp.face * 180.0 / M_PI);
        else
          NODELET_INFO("autonomy: goal (%.2f, %.2f) in %s, cost %.1f: a frontier", fp.goal.x, fp.goal.y,
                       map->header.frame_id.c_str(), fp.cost);
        logged_goal_ = fp.goal;
      }
      path_pub_.publish(path);
      std::lock_guard<std::mutex> lock(mutex_);
      plan_ = std::move(plan);
    } catch (const std::exception& e) {
      NODELET_WARN_THROTTLE(5.0, "autonomy: planner: %s", e.what());
    }
  }
}

void AutonomyNodelet::goalFailed(const Pose2D& goal_in_odom) {
  std::lock_guard<std::mutex> lock(planner_mutex_);
  planner_->blacklist(odom_from_map_.inverse().apply(goal_in_odom), ros::Time::now().toSec());
  NODELET_INFO("autonomy: frontier at (%.2f, %.2f) could not be reached; not chosen for %.0f s", goal_in_odom.x,
               goal_in_odom.y, planner_params_.blacklist_time);
}

void AutonomyNodelet::goalViewed(const Pose2D& goal_in_odom) {
  std::lock_guard<std::mutex> lock(planner_mutex_);
  const Pose2D view = odom_from_map_.inverse().apply(goal_in_odom);
  planner_->lookedFrom(view);
  NODELET_INFO("autonomy: looked into a pocket from (%.2f, %.2f) in the map; not a goal again until the search "
               "starts over (%zu looks)",
               view.x, view.y, planner_->looks());
}

void AutonomyNodelet::teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  rugbot_msgs::AutonomyState::Ptr state;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (supervisor_->mode() != Supervisor::Mode::kTeleop) {
      NODELET_INFO("autonomy: teleop took over; autonomy resumes on autonomy/start");
      selector_->reset();
      supervisor_->teleop();
      state = stateNow(rugbot_msgs::AutonomyState::TELEOP);
    }
  }
  cmd_pub_.publish(*msg);  // at once, not at the next cycle
  if (state) state_pub_.publish(state);
}

rugbot_msgs::AutonomyState::Ptr AutonomyNodelet::stateNow(std::uint8_t mode) const {
  // The operator sees a stop or a take-over with its command, not a cycle later (a cycle can be
  // late on a loaded machine: the package arena rostest once waited past its 0.15 s for it).
  rugbot_msgs::AutonomyState::Ptr state(new rugbot_msgs::AutonomyState);
  state->header.stamp = ros::Time::now();
  state->mode = mode;
  state->message = help_;
  state->flags_set = flagsSet();
  return state;
}

std::vector<std::string> AutonomyNodelet::flagsSet() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < rugbot_perception::kNumFlags; ++i)
    if (situation_.flags[i].set) names.push_back(rugbot_perception::flagName(static_cast<rugbot_perception::Flag>(i)));
  return names;
}

bool AutonomyNodelet::startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_->start();
  help_.clear();
  blocked_since_ = -1.0;
  planner_due_ = ros::Time::now().toSec() + planner_period_;
  res.success = true;
  res.message = "autonomy running";
  return true;
}

bool AutonomyNodelet::stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  rugbot_msgs::AutonomyState::Ptr state;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    supervisor_->stop();
    selector_->reset();
    state = stateNow(rugbot_msgs::AutonomyState::STOPPED);
  }
  publishCommand(TrackCommand{}, ros::Time::now());  // stop now, not at the driver's deadman
  state_pub_.publish(state);
  res.success = true;
  res.message = "autonomy stopped";
  return true;
}

void AutonomyNodelet::publishCommand(const TrackCommand& cmd, const ros::Time& stamp) {
  rugbot_msgs::TrackCommand msg;
  msg.header.stamp = stamp;
  msg.left = cmd.left;
  msg.right = cmd.right;
  msg.flipper = cmd.flipper;
  cmd_pub_.publish(msg);
}

void AutonomyNodelet::watchdog(const ros::TimerEvent& e) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (e.current_real.toSec() - last_cycle_ < 1.5 / rate_) return;  // Situations keep coming
  }
  cycle(e.current_real);
}

std::vector<Pose2D> AutonomyNodelet::teammatePoses() const {
  std::vector<Pose2D> poses;
  for (const std::string& frame : teammate_frames_) {
    try {
      const auto t = tf_buffer_->lookupTransform(odom_frame_, frame, ros::Time(0));
      poses.push_back(poseOf(t));
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: teammate %s not placed (%s); the guard does not see it", frame.c_str(), e.what());
    }
  }
  return poses;
}

bool AutonomyNodelet::searchArea(const std::string& frame, SearchArea* area) const {
  if (search_area_.empty()) return false;
  *area = SearchArea{search_area_[0], search_area_[1], search_area_[2], search_area_[3], Pose2D{}};
  if (search_area_frame_.empty() || search_area_frame_ == frame) return true;
  try {
    const auto t = tf_buffer_->lookupTransform(frame, search_area_frame_, ros::Time(0));
    area->frame = poseOf(t);
    return true;
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "autonomy: search area in %s not placed (%s); searching everywhere",
                          search_area_frame_.c_str(), e.what());
    return false;
  }
}

GridMap AutonomyNodelet::teamMap(const GridMap& grid, const std::string& frame) {
  GridMap team = grid;
  for (const auto& [topic, m] : teammate_maps_) {
    if (!m) continue;
    try {
      const auto t = tf_buffer_->lookupTransform(frame, m->header.frame_id, ros::Time(0));
      fillUnknownFrom(gridOf(*m), poseOf(t), &team);
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: teammate map %s not placed (%s); its frontiers count", topic.c_str(), e.what());
    }
  }
  return team;
}

void AutonomyNodelet::cycle(const ros::Time& stamp) {
  rugbot_msgs::AutonomyState::Ptr state(new rugbot_msgs::AutonomyState);
  rugbot_msgs::AutonomyTrace::Ptr trace(new rugbot_msgs::AutonomyTrace);
  state->header.stamp = trace->header.stamp = stamp;
  trace->behaviours = behaviour_names_;
  const double now = stamp.toSec();
  std::unique_lock<std::mutex> lock(mutex_);
  last_cycle_ = now;
  // Stale when either the Situation or the scan behind it stopped coming.
  supervisor_->sensorData(std::min(last_situation_, have_scan_ ? last_scan_ : last_situation_));
  const Supervisor::Mode mode = supervisor_->update(now);
  state->mode = trace->mode = static_cast<uint8_t>(mode);  // Mode's order is AutonomyState's
  state->message = help_;
  // The paper's PlannerTimer flag: raised every planner/period, lowered once the planner ran.
  auto& timer_flag = situation_[rugbot_perception::Flag::kPlannerTimer];
  timer_flag.set = mode == Supervisor::Mode::kRunning && now >= planner_due_;
  timer_flag.severity = timer_flag.set ? 1.0 : 0.0;
  state->flags_set = flagsSet();
  trace->flags_set = state->flags_set;
  TrackCommand command;
  bool drive = mode == Supervisor::Mode::kStale;  // zero speed on stale data
  if (mode == Supervisor::Mode::kRunning && blocked_since_ >= 0.0 && now - blocked_since_ >= guard_stuck_after_) {
    // The guard has let nothing move for a while: the robot is stuck even if it never pushed.
    auto& stuck = situation_[rugbot_perception::Flag::kStuck];
    stuck.set = true;
    stuck.severity = stuck.directional[0] = 1.0;
    state->flags_set.push_back(rugbot_perception::flagName(rugbot_perception::Flag::kStuck));
    trace->flags_set = state->flags_set;
  }
  guard_->setVictims(victimPositions());
  // What the guard keeps the body off, for rviz: twice a second is enough to look at.
  std::vector<rugbot_perception::Point3> guard_points;
  const bool show_guard = guard_pub_.getNumSubscribers() > 0 && now - guard_published_ >= 0.5;
  if (show_guard) {
    guard_published_ = now;
    guard_points = guard_->obstacles();
  }
  if (mode == Supervisor::Mode::kRunning) {
    BehaviourInput in;
    in.situation = &situation_;
    in.front_scan = have_scan_ ? &scan_ : nullptr;
    in.time = now;
    in.pose = have_pose_ ? &pose_ : nullptr;
    in.laser_mount = laser_mount_;
    in.body_half_width = std::max(-guard_params_.min_y, guard_params_.max_y);
    in.trail = &trail_;
    in.plan = &plan_;
    in.planner = this;
    if (!teammate_frames_.empty()) guard_->setTeammates(teammatePoses());
    if (have_pose_) {
      in.safe = [this](const TrackCommand& c) { return guard_->safe(c, pose_, &trail_); };
      in.safe_from = [this](const TrackCommand& c, const Pose2D& p) { return guard_->safe(c, p, &trail_); };
      in.clearance = [this](const Pose2D& p) { return guard_->clearance(p); };
    }
    const Selection sel = selector_->cycle(in);
    drive = true;
    bool blocked = false;
    command = have_pose_ ? guard_->guard(sel.command, pose_, &blocked, &trail_) : sel.command;
    // After a forget the guard lets only forward arcs through; a behaviour that only reverses or
    // turns would be held for good, so the robot creeps forward to relearn, unless forward is
    // where the trouble is (a ditch, a tilt).
    const bool forward_trouble = situation_[rugbot_perception::Flag::kDitch].set ||
                                 situation_[rugbot_perception::Flag::kRollPitch].set;
    TrackCommand creep;
    if (blocked && !forward_trouble && guard_->relearnCreep(pose_, &creep)) {
      creep.flipper = sel.command.flipper;
      command = creep;
      blocked = false;
    }
    trace->guarded = command.left != sel.command.left || command.right != sel.command.right;
    trace->blocked = blocked;
    // Held back: blocked, or let through only at a crawl that moves nothing (the dead end's
    // balance of Eq. (2)-(3) against the guard). Or standing still where nothing asked for it:
    // Eq. (2)-(3) with an obstacle straight ahead and both sides free command zero for ever, and
    // the Situation's Stuck is for a robot that does not move when driven. Victim Found's wait
    // (not interruptible) is a deliberate stop.
    const bool crawl = std::max(std::abs(command.left), std::abs(command.right)) < 0.02;
    const bool guard_held = blocked || (trace->guarded && crawl);
    const bool held = guard_held || (crawl && sel.winner->interruptible());
    if (!held) blocked_since_ = -1.0;
    else if (blocked_since_ < 0.0) blocked_since_ = now;
    else if (guard_held && now - blocked_since_ > 3.0 * guard_stuck_after_ && guard_->points() > 0) {
      // Held for long: what the guard remembers of the blind side may be the world shifted by
      // slip (belts pushing a wall). Look again instead of freezing for good; until the robot has
      // driven forward a little, the guard lets nothing reverse or turn on the spot into the blind
      // side, so Back Off asks the operator rather than reverse into a wall that was real.
      NODELET_WARN("autonomy: the collision guard held the robot %.1f s; forgetting its memory of the blind side",
                   now - blocked_since_);
      guard_->forget();
      blocked_since_ = now;  // once per hold: the next forget only if it holds as long again
    }
    if (timer_flag.set && sel.winner->handles(rugbot_perception::Flag::kPlannerTimer))
      planner_due_ = now + planner_period_;
    state->behaviour = trace->winner = sel.winner->name();
    trace->unfinished = sel.winner->sequenceUnfinished();
    trace->suitability.assign(sel.suitability.begin(), sel.suitability.end());
    if (!sel.winner->helpRequest().empty()) {
      help_ = sel.winner->name() + ": " + sel.winner->helpRequest();
      NODELET_WARN("autonomy: stopped: %s", help_.c_str());
      supervisor_->stop();
      selector_->reset();
      command = TrackCommand{};
      state->mode = trace->mode = rugbot_msgs::AutonomyState::STOPPED;
      state->message = help_;
    }
  }
  lock.unlock();
  if (show_guard) guard_pub_.publish(cloudOf(guard_points, odom_frame_, stamp));
  trace->left = static_cast<float>(command.left);
  trace->right = static_cast<float>(command.right);
  trace->flipper = static_cast<float>(command.flipper);
  if (drive) publishCommand(command, stamp);
  state_pub_.publish(state);
  trace_pub_.publish(trace);
}

}  // namespace rugbot_autonomy

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::AutonomyNodelet, nodelet::Nodelet)
