// SPDX-License-Identifier: BSD-3-Clause
// The paper's autonomy thread as a nodelet: each Situation runs a cycle of the Executive (who
// drives, the selection, the collision guard) and sends its track command; the operator starts
// and stops it, and teleop takes over at once. The motion planner thread (PlannerThread) runs
// the ExplorationPlanner on each map (paper Fig. 7). This file holds tf, conversions and the
// sensor callbacks; what they decide is in the core classes and their gtests.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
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
#include "rugbot_autonomy/executive.h"
#include "rugbot_perception/cloud_conversions.h"
#include "rugbot_perception/cloud_filter.h"
#include "rugbot_perception/conversions.h"
#include "rugbot_perception/steep_obstacles.h"
#include "autonomy_config.h"
#include "planner_thread.h"
#include "msg_conversions.h"

namespace rugbot_autonomy {

using rugbot_common::guarded;

class AutonomyNodelet : public nodelet::Nodelet, public PlanFeedback {
 public:
  AutonomyNodelet() : loader_("rugbot_autonomy", "rugbot_autonomy::Behaviour") {}
  ~AutonomyNodelet() override {
    planner_.reset();  // joins its thread, which calls into this nodelet
    timer_.stop();
    executive_.reset();
    selector_.reset();
    behaviours_.clear();  // before loader_ unloads their libraries
  }

  /** PlanFeedback, inside a cycle (under mutex_): queued for the planner's next run. */
  void goalFailed(const Pose2D& goal_in_odom) override;
  void goalViewed(const Pose2D& goal_in_odom) override;

 private:
  void onInit() override;
  void situationCb(const rugbot_msgs::Situation::ConstPtr& msg);
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  /** A depth cloud: its steep obstacle points (what lies below the laser) go to the guard. */
  void depthCb(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void victimsCb(const rugbot_msgs::VictimArray::ConstPtr& msg);
  /** The found victims (not rejected) in the odometry frame now (if tf places their map). */
  std::vector<rugbot_perception::Point3> victimPositions() const;
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);
  /** A stock teleop's Twist (teleop_twist_keyboard, teleop_twist_joy): the same take-over. */
  void cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg);
  bool startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  /** The state for `mode` now, published at once by stop and teleop; the caller holds mutex_. */
  rugbot_msgs::AutonomyState::Ptr stateNow(std::uint8_t mode) const;
  void watchdog(const ros::TimerEvent& e);
  /** One cycle of the executive at `now`; the callers guard it. */
  void cycle(const ros::Time& now);
  void publishCommand(const TrackCommand& cmd, const ros::Time& stamp);

  // ROS communication
  ros::Subscriber situation_sub_, scan_sub_, odom_sub_, teleop_sub_, cmd_vel_sub_, depth_sub_, victims_sub_;
  ros::Publisher cmd_pub_, state_pub_, trace_pub_, guard_pub_;
  double guard_published_ = -1e300;  ///< when autonomy/guard_points was last sent [s]
  ros::ServiceServer start_srv_, stop_srv_;
  ros::Timer timer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  AutonomyConfig config_;
  std::unique_ptr<rugbot_perception::CloudFilter> depth_filter_;  ///< depth callback only
  Eigen::Isometry3f depth_mount_ = Eigen::Isometry3f::Identity();
  bool have_depth_mount_ = false;  ///< depth callback only

  // Cycle state, guarded by mutex_ for the planner thread. The callbacks (sensors, services,
  // teleop, the watchdog) are all on the nodelet's single-threaded queue, which runs one at a time:
  // a stop or a take-over comes before a cycle or after it, never between its decision and its
  // command. Moved to getMTNodeHandle(), they would need the command published under the lock.
  std::mutex mutex_;
  pluginlib::ClassLoader<Behaviour> loader_;
  std::vector<boost::shared_ptr<Behaviour>> behaviours_;
  std::vector<std::string> behaviour_names_;
  std::unique_ptr<BehaviourSelector> selector_;
  std::unique_ptr<CollisionGuard> guard_;
  std::unique_ptr<Executive> executive_;
  rugbot_perception::LaserScan scan_;
  bool have_scan_ = false, have_pose_ = false;
  std::atomic<bool> have_mount_{false};  // read outside mutex_ by the scan callback
  Pose2D laser_mount_;
  double last_cycle_ = -1e300;
  Pose2D pose_;
  Trail trail_;
  std::vector<Pose2D> views_;  ///< camera poses (odometry) since the planner last took them
  Pose2D last_view_;
  rugbot_msgs::VictimArray::ConstPtr victims_;  ///< the tracker's latest list
  Plan plan_;                 ///< the planner thread's latest, in the odometry frame
  Pose2D odom_from_map_;      ///< of plan_
  std::unique_ptr<PlannerThread> planner_;  ///< last: its thread calls into the state above
};

void AutonomyNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    config_ = readAutonomyConfig(pnh);
    guard_ = std::make_unique<CollisionGuard>(config_.guard, config_.geometry);
    selector_ = loadBehaviours(pnh, config_.default_behaviour, &loader_, &behaviours_, &behaviour_names_);
    executive_ = std::make_unique<Executive>(config_.executive, selector_.get(), guard_.get());
  } catch (const std::exception& e) {
    NODELET_FATAL("autonomy: bad configuration in %s: %s; autonomy is unavailable",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  {
    // The depth camera's flying pixels and the robot's own flippers go before steepness is judged;
    // the organised layout stays, for the walk down each column.
    rugbot_perception::CloudFilterParams fp;
    fp.max_range = 2.0 * config_.guard.max_range;
    fp.keep_organised = true;
    depth_filter_ = std::make_unique<rugbot_perception::CloudFilter>(fp);
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  cmd_pub_ = nh.advertise<rugbot_msgs::TrackCommand>("track_cmd", 1);
  state_pub_ = nh.advertise<rugbot_msgs::AutonomyState>("autonomy/state", 1, /*latch=*/true);
  trace_pub_ = nh.advertise<rugbot_msgs::AutonomyTrace>("autonomy/trace", 10);
  guard_pub_ = nh.advertise<sensor_msgs::PointCloud2>("autonomy/guard_points", 1);
  situation_sub_ = nh.subscribe<rugbot_msgs::Situation>(
      "situation", 1, guarded("autonomy: situation", &AutonomyNodelet::situationCb, this), ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  scan_sub_ = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_front", 1, guarded("autonomy: scan_front", &AutonomyNodelet::scanCb, this));
  odom_sub_ = nh.subscribe<nav_msgs::Odometry>("odom", 5, guarded("autonomy: odom", &AutonomyNodelet::odomCb, this));
  teleop_sub_ = nh.subscribe<rugbot_msgs::TrackCommand>(
      "teleop/track_cmd", 1, guarded("autonomy: teleop/track_cmd", &AutonomyNodelet::teleopCb, this));
  // A stock teleop publishes cmd_vel. The full stack's launch files give the base drivers their
  // own base/cmd_vel, so a Twist comes here and takes over as teleop does, never past the
  // autonomy to the base (docs/safety.md).
  cmd_vel_sub_ = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 1, guarded("autonomy: cmd_vel", &AutonomyNodelet::cmdVelCb, this));
  if (config_.guard.victim_radius > 0.0)
    victims_sub_ = nh.subscribe<rugbot_msgs::VictimArray>(
        "victims", 1, guarded("autonomy: victims", &AutonomyNodelet::victimsCb, this));
  if (!config_.depth_cloud.empty())
    depth_sub_ = nh.subscribe<sensor_msgs::PointCloud2>(
        config_.depth_cloud, 1, guarded("autonomy: " + config_.depth_cloud, &AutonomyNodelet::depthCb, this));
  start_srv_ = nh.advertiseService("autonomy/start", &AutonomyNodelet::startCb, this);
  stop_srv_ = nh.advertiseService("autonomy/stop", &AutonomyNodelet::stopCb, this);
  // Cycles run on each Situation; the watchdog runs them when Situations stop coming, so stale
  // data still brings the robot to a stop.
  timer_ = nh.createTimer(ros::Duration(1.0 / config_.rate), guarded("autonomy: cycle", &AutonomyNodelet::watchdog, this));
  // The motion planner thread: it takes the cycle's state under mutex_ and gives back the plan.
  PlannerThread::Hooks hooks;
  hooks.snapshot = [this](CycleSnapshot* now) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_pose_) return false;
    now->pose = pose_;
    now->views.swap(views_);
    now->victims = victimPositions();
    now->below = guard_->depthObstacles();
    return true;
  };
  hooks.walls = [this](std::vector<rugbot_perception::Point3> walls) {
    std::lock_guard<std::mutex> lock(mutex_);
    guard_->setMapWalls(walls);
  };
  hooks.plan = [this](Plan plan, const Pose2D& odom_from_map) {
    std::lock_guard<std::mutex> lock(mutex_);
    plan_ = std::move(plan);
    odom_from_map_ = odom_from_map;
  };
  planner_ = std::make_unique<PlannerThread>(config_, *tf_buffer_, nh, std::move(hooks));
  NODELET_INFO("autonomy: %zu behaviours loaded, stopped until autonomy/start", behaviours_.size());
}

void AutonomyNodelet::situationCb(const rugbot_msgs::Situation::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    executive_->situation(rugbot_perception::fromMsg(*msg), now.toSec());
  }
  cycle(now);
}

void AutonomyNodelet::scanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  if (!have_mount_) {
    // The laser's mount, once, from the URDF through tf: turns in place check their sweep with it.
    try {
      const auto t = tf_buffer_->lookupTransform(config_.base_frame, msg->header.frame_id, ros::Time(0));
      std::lock_guard<std::mutex> lock(mutex_);
      laser_mount_ = poseOf(t);
      have_mount_ = true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: no tf %s <- %s yet: %s", config_.base_frame.c_str(), msg->header.frame_id.c_str(), e.what());
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  scan_ = rugbot_perception::fromMsg(*msg);
  have_scan_ = true;
  if (have_pose_ && have_mount_) guard_->addScan(scan_, compose(pose_, laser_mount_), msg->header.stamp.toSec());
  executive_->scanArrived(ros::Time::now().toSec());
}

void AutonomyNodelet::depthCb(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  const std::string problem = rugbot_perception::cloudProblem(*msg);
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "autonomy: %s refused: %s", config_.depth_cloud.c_str(), problem.c_str());
    return;
  }
  if (!have_depth_mount_) {
    try {
      depth_mount_ = tf2::transformToEigen(tf_buffer_->lookupTransform(config_.base_frame, msg->header.frame_id, ros::Time(0)))
                         .cast<float>();
      have_depth_mount_ = true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "autonomy: no tf %s <- %s yet: %s", config_.base_frame.c_str(), msg->header.frame_id.c_str(),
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
                                          config_.steep);
  const Eigen::Vector3f mount = depth_mount_.translation();
  const Eigen::Vector3f axis = depth_mount_.linear().col(0);  // the optical axis in base_link
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_pose_) return;
  for (rugbot_perception::Point3& p : pts) {
    const Pose2D q = compose(pose_, Pose2D{p.x, p.y, 0.0});
    p = {q.x, q.y, p.z};
  }
  DepthView view = config_.depth_view;
  view.pose = compose(pose_, Pose2D{mount.x(), mount.y(), std::atan2(axis.y(), axis.x())});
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
  Pose2D odom_from_victims;
  try {
    odom_from_victims = poseOf(tf_buffer_->lookupTransform(config_.odom_frame, victims_->header.frame_id, ros::Time(0)));
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "autonomy: victims not placed (%s); the guard does not see them", e.what());
    return out;
  }
  for (const rugbot_msgs::Victim& v : victims_->victims) {
    if (v.state == rugbot_msgs::Victim::DISCARDED) continue;  // the operator said it is no one
    const Pose2D p = compose(odom_from_victims, Pose2D{v.position.x, v.position.y, 0.0});
    out.push_back(rugbot_perception::Point3{p.x, p.y, v.position.z});
  }
  return out;
}

void AutonomyNodelet::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  pose_.x = msg->pose.pose.position.x;
  pose_.y = msg->pose.pose.position.y;
  pose_.yaw = tf2::getYaw(msg->pose.pose.orientation);
  have_pose_ = true;
  executive_->odometryArrived(ros::Time::now().toSec());
  trail_.add(pose_);
  if (!config_.exploration.search) return;
  // A camera pose every few degrees or centimetres is enough for the coverage at its range.
  if (views_.empty() || std::hypot(pose_.x - last_view_.x, pose_.y - last_view_.y) > 0.05 ||
      std::abs(normalizeAngle(pose_.yaw - last_view_.yaw)) > 0.05) {
    if (views_.size() < 10000) views_.push_back(pose_);  // a planner that is not running takes none
    last_view_ = pose_;
  }
}

void AutonomyNodelet::goalFailed(const Pose2D& goal_in_odom) {
  planner_->exploration().goalFailed(compose(inverse(odom_from_map_), goal_in_odom), ros::Time::now().toSec());
  NODELET_INFO("autonomy: frontier at (%.2f, %.2f) could not be reached; not chosen for %.0f s", goal_in_odom.x,
               goal_in_odom.y, config_.exploration.planner.blacklist_time);
}

void AutonomyNodelet::goalViewed(const Pose2D& goal_in_odom) {
  const Pose2D view = compose(inverse(odom_from_map_), goal_in_odom);
  planner_->exploration().goalViewed(view);
  NODELET_INFO("autonomy: looked into a pocket from (%.2f, %.2f) in the map; not a goal again until the search "
               "starts over",
               view.x, view.y);
}

void AutonomyNodelet::teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  rugbot_msgs::AutonomyState::Ptr state;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (executive_->teleop()) {
      NODELET_INFO("autonomy: teleop took over; autonomy resumes on autonomy/start");
      state = stateNow(rugbot_msgs::AutonomyState::TELEOP);
    }
  }
  cmd_pub_.publish(*msg);  // at once, not at the next cycle
  if (state) state_pub_.publish(state);
}

void AutonomyNodelet::cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg) {
  const TrackCommand c = config_.geometry.command(msg->linear.x, msg->angular.z);
  rugbot_msgs::TrackCommand::Ptr out(new rugbot_msgs::TrackCommand);
  out->header.stamp = ros::Time::now();
  out->left = c.left;
  out->right = c.right;
  out->flipper = std::numeric_limits<double>::quiet_NaN();  // a Twist says nothing of the flippers: they keep their angle
  teleopCb(out);
}

rugbot_msgs::AutonomyState::Ptr AutonomyNodelet::stateNow(std::uint8_t mode) const {
  // The operator sees a stop or a take-over with its command, not a cycle later (a cycle can be
  // late on a loaded machine: the package arena rostest once waited past its 0.15 s for it).
  rugbot_msgs::AutonomyState::Ptr state(new rugbot_msgs::AutonomyState);
  state->header.stamp = ros::Time::now();
  state->mode = mode;
  state->message = executive_->help();
  state->flags_set = executive_->flagsSet();
  return state;
}

bool AutonomyNodelet::startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  executive_->start(ros::Time::now().toSec());
  res.success = true;
  res.message = "autonomy running";
  return true;
}

bool AutonomyNodelet::stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  rugbot_msgs::AutonomyState::Ptr state;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    executive_->stop();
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
    if (e.current_real.toSec() - last_cycle_ < 1.5 / config_.rate) return;  // Situations keep coming
  }
  cycle(e.current_real);
}

void AutonomyNodelet::cycle(const ros::Time& stamp) {
  rugbot_msgs::AutonomyState::Ptr state(new rugbot_msgs::AutonomyState);
  rugbot_msgs::AutonomyTrace::Ptr trace(new rugbot_msgs::AutonomyTrace);
  state->header.stamp = trace->header.stamp = stamp;
  trace->behaviours = behaviour_names_;
  const double now = stamp.toSec();
  std::unique_lock<std::mutex> lock(mutex_);
  last_cycle_ = now;
  guard_->setVictims(victimPositions());
  if (!config_.teammate_frames.empty() && executive_->mode() == Supervisor::Mode::kRunning)
    guard_->setTeammates(lookupPoses(*tf_buffer_, config_.teammate_frames, config_.odom_frame));
  // What the guard keeps the body off, for rviz: twice a second is enough to look at.
  std::vector<rugbot_perception::Point3> guard_points;
  const bool show_guard = guard_pub_.getNumSubscribers() > 0 && now - guard_published_ >= 0.5;
  if (show_guard) {
    guard_published_ = now;
    guard_points = guard_->obstacles();
  }
  ExecutiveInput in;
  in.front_scan = have_scan_ ? &scan_ : nullptr;
  in.pose = have_pose_ ? &pose_ : nullptr;
  in.laser_mount = laser_mount_;
  in.trail = &trail_;
  in.plan = &plan_;
  in.planner = this;
  const ExecutiveStep step = executive_->step(in, now);
  lock.unlock();
  for (const std::string& w : step.warnings) NODELET_WARN("autonomy: %s", w.c_str());
  state->mode = trace->mode = static_cast<uint8_t>(step.mode);  // Mode's order is AutonomyState's
  state->message = step.help;
  state->flags_set = trace->flags_set = step.flags_set;
  if (step.winner) state->behaviour = trace->winner = step.winner->name();
  trace->unfinished = step.unfinished;
  trace->guarded = step.guarded;
  trace->blocked = step.blocked;
  trace->suitability.assign(step.suitability.begin(), step.suitability.end());
  trace->left = static_cast<float>(step.command.left);
  trace->right = static_cast<float>(step.command.right);
  trace->flipper = static_cast<float>(step.command.flipper);
  if (show_guard) guard_pub_.publish(cloudOf(guard_points, config_.odom_frame, stamp));
  if (step.drive) publishCommand(step.command, stamp);
  state_pub_.publish(state);
  trace_pub_.publish(trace);
}

}  // namespace rugbot_autonomy

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::AutonomyNodelet, nodelet::Nodelet)
