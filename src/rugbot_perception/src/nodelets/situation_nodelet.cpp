// SPDX-License-Identifier: BSD-3-Clause
// Analyses the sensors into the Situation, published at the front laser's rate: front-laser
// obstacles, inclined-laser obstacles and ditches, Stuck from odometry, RollPitch from the gyro,
// MotorsStalling from motor_status, the victim flags from the tracker's `victims`; and the
// markers that draw it.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/MotorStatus.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <rugbot_msgs/VictimArray.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_perception/conversions.h"
#include "rugbot_perception/disc_obstacles.h"
#include "rugbot_perception/front_laser_severity.h"
#include "rugbot_perception/inclined_laser_hazards.h"
#include "rugbot_perception/situation_builder.h"
#include "rugbot_perception/situation_markers.h"
#include "rugbot_perception/slope_filter.h"
#include "rugbot_perception/stuck_detector.h"

namespace rugbot_perception {

using rugbot_common::guarded;

class SituationNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void inclinedScanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void imuCb(const sensor_msgs::Imu::ConstPtr& msg);
  void motorCb(const rugbot_msgs::MotorStatus::ConstPtr& msg);
  void trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);
  void victimsCb(const rugbot_msgs::VictimArray::ConstPtr& msg);
  bool calibrateCb(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  /** Looks up a sensor's pose in base_link once (the mounts are fixed joints of the URDF). */
  bool lookupMount(const std::string& frame, tf2::Transform* mount);
  /** @brief Makes inclined_ from the laser's mount in tf once; false while tf lacks it. mutex_ not held. */
  bool ensureInclined(const std::string& frame);
  /** @brief Found victims as discs in the front scan (victims/obstacle_radius). */
  void shadeVictims(const sensor_msgs::LaserScan& msg, LaserScan* scan);
  /** Warns (throttled, once per topic and problem) about a scan that does not fit the config. */
  void checkScan(const char* topic, const sensor_msgs::LaserScan& msg, int expected_beams, std::string* last);
  void loadCalibration();
  void updateLayout(const sensor_msgs::LaserScan& front);

  // Configuration.
  std::string base_frame_ = "base_link";
  double min_drive_speed_ = 0.0;  // [m/s] at or below this command the robot is not trying to move
  double inclined_max_age_ = 0.3;  // [s] an older inclined scan is not applied
  double inclined_silent_after_ = 1.0;  // [s] no inclined scan for this long: the inclined laser is blind
  int front_beams_ = 682, inclined_beams_ = 682;  // what the config expects (warned, not refused)
  int calibration_scans_ = 20;
  double calibration_timeout_ = 10.0;  // [s] wall time for the calibration scans to arrive
  std::string calibration_file_;
  FrontLaserParams front_params_;

  ros::Subscriber front_sub_, inclined_sub_, odom_sub_, imu_sub_, motor_sub_, cmd_sub_, victims_sub_;
  VictimFlagParams victim_params_;
  ros::Publisher situation_pub_, markers_pub_;
  ros::ServiceServer calibrate_srv_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<FrontLaserSeverity> front_;
  std::unique_ptr<SituationBuilder> builder_;
  std::unique_ptr<AttitudeMonitor> attitude_monitor_;
  std::string front_problem_, inclined_problem_;  // the last warned, so each is said once
  bool layout_ready_ = false;
  SituationLayout layout_;

  std::mutex mutex_;  // guards everything below: written by callbacks on several threads
  std::unique_ptr<StuckDetector> stuck_;
  std::unique_ptr<SlopeFilter> slope_;  // a ramp's crest and foot are not a ditch and a step
  double travel_ = 0.0;                 // [m] odometry's path length
  std::optional<std::pair<double, double>> last_xy_;
  std::unique_ptr<InclinedLaserHazards> inclined_;  // null until the mount is known from tf
  InclinedLaserParams inclined_params_;
  std::vector<double> pending_calibration_;  // loaded from the file before the mount was known
  bool driving_ = false;
  double pitch_ = 0.0;
  AttitudeSeverity attitude_;
  bool stall_left_ = false, stall_right_ = false, stall_flipper_ = false;
  InclinedHazards inclined_hazards_;
  std::vector<VictimSummary> victims_;  // from the tracker's latest `victims`
  std::vector<tf2::Vector3> victim_positions_;  // of the same, in victims_frame_
  std::string victims_frame_;
  double victim_obstacle_radius_ = 0.4;  // [m] found victims are obstacles this wide (0: not)
  ros::Time inclined_stamp_;
};

namespace {
FrontLaserParams loadFrontLaserParams(const ros::NodeHandle& nh) {
  FrontLaserParams p;
  nh.param("f_right_min", p.f_right_min, p.f_right_min);
  nh.param("f_right_max", p.f_right_max, p.f_right_max);
  nh.param("f_front_min", p.f_front_min, p.f_front_min);
  nh.param("f_front_max", p.f_front_max, p.f_front_max);
  nh.param("f_left_min", p.f_left_min, p.f_left_min);
  nh.param("f_left_max", p.f_left_max, p.f_left_max);
  nh.param("d_min", p.d_min, p.d_min);
  nh.param("d_max", p.d_max, p.d_max);
  nh.param("d_ignore_side", p.d_ignore_side, p.d_ignore_side);
  nh.param("d_sd", p.d_sd, p.d_sd);
  nh.param("d_shd", p.d_shd, p.d_shd);
  nh.param("d_side_max", p.d_side_max, p.d_side_max);
  return p;
}

InclinedLaserParams loadInclinedLaserParams(const ros::NodeHandle& nh) {
  InclinedLaserParams p;
  nh.param("max_beam_angle", p.max_beam_angle, p.max_beam_angle);
  nh.param("front_half_angle", p.front_half_angle, p.front_half_angle);
  nh.param("obstacle_min", p.obstacle_min, p.obstacle_min);
  nh.param("obstacle_max", p.obstacle_max, p.obstacle_max);
  nh.param("fall_min", p.fall_min, p.fall_min);
  nh.param("fall_max", p.fall_max, p.fall_max);
  nh.param("swath_half_width", p.swath_half_width, p.swath_half_width);
  nh.param("median_beams", p.median_beams, p.median_beams);
  p.validate();
  return p;
}

StuckParams loadStuckParams(const ros::NodeHandle& nh) {
  StuckParams p;
  int window = static_cast<int>(p.window);
  nh.param("sample_period", p.sample_period, p.sample_period);
  nh.param("window", window, window);
  nh.param("min_translation", p.min_translation, p.min_translation);
  nh.param("min_rotation", p.min_rotation, p.min_rotation);
  if (window < 0) throw std::invalid_argument("stuck/window must be >= 2");
  p.window = static_cast<std::size_t>(window);
  return p;
}

AttitudeParams loadAttitudeParams(const ros::NodeHandle& nh) {
  AttitudeParams p;
  nh.param("roll_warn", p.roll_warn, p.roll_warn);
  nh.param("roll_max", p.roll_max, p.roll_max);
  nh.param("pitch_warn", p.pitch_warn, p.pitch_warn);
  nh.param("pitch_max", p.pitch_max, p.pitch_max);
  return p;
}

/** Yaw of an orientation, and roll and pitch where wanted [rad]. */
double rollPitchYaw(const tf2::Quaternion& q, double* roll = nullptr, double* pitch = nullptr) {
  double r, p, y;
  tf2::Matrix3x3(q).getRPY(r, p, y);
  if (roll) *roll = r;
  if (pitch) *pitch = p;
  return y;
}

double rollPitchYaw(const geometry_msgs::Quaternion& q, double* roll = nullptr, double* pitch = nullptr) {
  return rollPitchYaw(tf2::Quaternion(q.x, q.y, q.z, q.w), roll, pitch);
}

SituationParams loadSituationParams(const ros::NodeHandle& nh) {
  SituationParams p;
  for (std::size_t i = 0; i < kNumFlags; ++i)
    nh.param(flagName(static_cast<Flag>(i)), p.priorities[i], p.priorities[i]);
  return p;
}

/** $ROS_HOME (else ~/.ros)/rugbot/inclined_laser_calibration.txt: where roslaunch keeps state. */
std::string defaultCalibrationFile() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string dir = ros_home ? ros_home : std::string(home ? home : ".") + "/.ros";
  return dir + "/rugbot/inclined_laser_calibration.txt";
}

/** The angle [rad] at fraction f of a scan's field of view. */
double angleAt(const sensor_msgs::LaserScan& s, double f) {
  const double span = s.ranges.empty() ? 0.0 : s.angle_increment * static_cast<double>(s.ranges.size() - 1);
  return s.angle_min + f * span;
}
}  // namespace

void SituationNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    front_params_ = loadFrontLaserParams(ros::NodeHandle(pnh, "front_laser"));
    front_ = std::make_unique<FrontLaserSeverity>(front_params_);
    inclined_params_ = loadInclinedLaserParams(ros::NodeHandle(pnh, "inclined_laser"));
    builder_ = std::make_unique<SituationBuilder>(
        loadSituationParams(ros::NodeHandle(pnh, "priorities")));
    stuck_ = std::make_unique<StuckDetector>(loadStuckParams(ros::NodeHandle(pnh, "stuck")));
    SlopeParams slope;
    pnh.param("inclined_laser/max_slope", slope.max_slope, slope.max_slope);
    pnh.param("inclined_laser/slope_flat", slope.flat, slope.flat);
    slope_ = std::make_unique<SlopeFilter>(slope, inclined_params_);
    attitude_monitor_ =
        std::make_unique<AttitudeMonitor>(loadAttitudeParams(ros::NodeHandle(pnh, "attitude")));
    pnh.param("stuck/min_drive_speed", min_drive_speed_, min_drive_speed_);
    pnh.param("base_frame", base_frame_, base_frame_);
    pnh.param("front_laser/beams", front_beams_, front_beams_);
    pnh.param("inclined_laser/beams", inclined_beams_, inclined_beams_);
    pnh.param("inclined_laser/max_age", inclined_max_age_, inclined_max_age_);
    pnh.param("inclined_laser/silent_after", inclined_silent_after_, inclined_silent_after_);
    pnh.param("inclined_laser/calibration_scans", calibration_scans_, calibration_scans_);
    pnh.param("inclined_laser/calibration_timeout", calibration_timeout_, calibration_timeout_);
    pnh.param("inclined_laser/calibration_file", calibration_file_, std::string());
    pnh.param("victims/recent", victim_params_.recent, victim_params_.recent);
    pnh.param("victims/wait_timeout", victim_params_.wait_timeout, victim_params_.wait_timeout);
    pnh.param("victims/obstacle_radius", victim_obstacle_radius_, victim_obstacle_radius_);
    if (!(victim_obstacle_radius_ >= 0.0)) throw std::invalid_argument("victims/obstacle_radius must be >= 0");
    victim_params_.validate();
    if (calibration_scans_ < 1) throw std::invalid_argument("inclined_laser/calibration_scans must be >= 1");
    if (!(inclined_max_age_ > 0.0)) throw std::invalid_argument("inclined_laser/max_age must be > 0");
    if (!(inclined_silent_after_ >= inclined_max_age_))
      throw std::invalid_argument("inclined_laser/silent_after must be >= inclined_laser/max_age");
  } catch (const std::exception& e) {
    NODELET_FATAL("situation: bad parameter in %s: %s; no situation will be published",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  if (calibration_file_.empty()) calibration_file_ = defaultCalibrationFile();
  loadCalibration();

  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  situation_pub_ = nh.advertise<rugbot_msgs::Situation>("situation", 10);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("situation/markers", 2);
  front_sub_ = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_front", 5, guarded("situation: scan_front", &SituationNodelet::frontScanCb, this));
  inclined_sub_ = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_down", 5, guarded("situation: scan_down", &SituationNodelet::inclinedScanCb, this));
  odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
      "odom", 10, guarded("situation: odom", &SituationNodelet::odomCb, this));
  imu_sub_ = nh.subscribe<sensor_msgs::Imu>(
      "imu/data", 10, guarded("situation: imu/data", &SituationNodelet::imuCb, this));
  motor_sub_ = nh.subscribe<rugbot_msgs::MotorStatus>(
      "motor_status", 10, guarded("situation: motor_status", &SituationNodelet::motorCb, this));
  cmd_sub_ = nh.subscribe<rugbot_msgs::TrackCommand>(
      "track_cmd", 10, guarded("situation: track_cmd", &SituationNodelet::trackCmdCb, this));
  victims_sub_ = nh.subscribe<rugbot_msgs::VictimArray>(
      "victims", 2, guarded("situation: victims", &SituationNodelet::victimsCb, this));
  // The service waits for scans that arrive on the nodelet's own queue: it must run on another.
  calibrate_srv_ = getMTPrivateNodeHandle().advertiseService("calibrate_inclined_laser",
                                                            &SituationNodelet::calibrateCb, this);
}

void SituationNodelet::loadCalibration() {
  if (!std::filesystem::exists(calibration_file_)) {
    NODELET_INFO("situation: no inclined-laser calibration in %s yet (call ~calibrate_inclined_laser "
                 "standing on flat ground)", calibration_file_.c_str());
    return;
  }
  InclinedLaserHazards loader(inclined_params_, InclinedLaserMount());
  try {
    loader.loadCalibration(calibration_file_);
  } catch (const std::exception& e) {
    NODELET_ERROR("situation: ignoring the inclined-laser calibration: %s", e.what());
    return;
  }
  NODELET_INFO("situation: inclined-laser calibration of %zu beams from %s", loader.calibration().size(),
               calibration_file_.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  pending_calibration_ = loader.calibration();
}

void SituationNodelet::shadeVictims(const sensor_msgs::LaserScan& msg, LaserScan* scan) {
  std::vector<tf2::Vector3> positions;
  std::string frame;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (victim_obstacle_radius_ <= 0.0 || victim_positions_.empty()) return;
    positions = victim_positions_;
    frame = victims_frame_;
  }
  // The victims where the laser is now; a victim lies below it, so the front laser never sees it.
  geometry_msgs::TransformStamped t;
  try {
    t = tf_buffer_->lookupTransform(msg.header.frame_id, frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "situation: victims are not obstacles yet: %s", e.what());
    return;
  }
  const auto& q = t.transform.rotation;
  const tf2::Transform laser_from_victims(tf2::Quaternion(q.x, q.y, q.z, q.w),
                                          tf2::Vector3(t.transform.translation.x, t.transform.translation.y,
                                                       t.transform.translation.z));
  std::vector<Disc> discs;
  for (const tf2::Vector3& p : positions) {
    const tf2::Vector3 v = laser_from_victims * p;
    if (v.x() * v.x() + v.y() * v.y() < 25.0) discs.push_back(Disc{v.x(), v.y(), victim_obstacle_radius_});
  }
  shadeDiscs(discs, scan);
}

bool SituationNodelet::lookupMount(const std::string& frame, tf2::Transform* mount) {
  std::string error;
  if (!tf_buffer_->canTransform(base_frame_, frame, ros::Time(0), &error)) {
    NODELET_WARN_THROTTLE(5.0, "situation: no transform %s -> %s yet (%s); waiting for the robot model",
                          base_frame_.c_str(), frame.c_str(), error.c_str());
    return false;
  }
  const geometry_msgs::TransformStamped t = tf_buffer_->lookupTransform(base_frame_, frame, ros::Time(0));
  const auto& q = t.transform.rotation;
  mount->setOrigin(tf2::Vector3(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z));
  mount->setRotation(tf2::Quaternion(q.x, q.y, q.z, q.w));
  return true;
}

void SituationNodelet::checkScan(const char* topic, const sensor_msgs::LaserScan& msg, int expected_beams,
                                 std::string* last) {
  std::string problem = scanProblem(fromMsg(msg));
  if (problem.empty() && static_cast<int>(msg.ranges.size()) != expected_beams)
    problem = std::to_string(msg.ranges.size()) + " beams where the config expects " +
              std::to_string(expected_beams) + " (the sectors follow the real count)";
  if (!problem.empty() && problem != *last)
    NODELET_WARN_THROTTLE(10.0, "situation: %s: %s", topic, problem.c_str());
  *last = problem;
}

void SituationNodelet::trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A robot that is not asked to move is standing, not stuck: restart the window. Deliberate
  // stops are exact zeros; Obstacle Avoidance's near-zero balance in a dead end is being stuck.
  driving_ = std::abs(msg->left) > min_drive_speed_ || std::abs(msg->right) > min_drive_speed_;
  if (!driving_) stuck_->reset();
}

void SituationNodelet::victimsCb(const rugbot_msgs::VictimArray::ConstPtr& msg) {
  std::vector<VictimSummary> v;
  std::vector<tf2::Vector3> positions;
  for (const rugbot_msgs::Victim& m : msg->victims) {
    positions.emplace_back(m.position.x, m.position.y, m.position.z);
    VictimSummary s;
    s.pending = m.state == rugbot_msgs::Victim::PENDING;
    s.thermal_evidence = m.thermal_evidence;
    s.motion_evidence = m.motion_evidence;
    s.first_seen = m.first_seen.toSec();
    s.last_seen = m.last_seen.toSec();
    v.push_back(s);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  victims_ = std::move(v);
  victim_positions_ = std::move(positions);
  victims_frame_ = msg->header.frame_id;
}

void SituationNodelet::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  const double yaw = rollPitchYaw(msg->pose.pose.orientation);
  std::lock_guard<std::mutex> lock(mutex_);
  const double x = msg->pose.pose.position.x, y = msg->pose.pose.position.y;
  if (std::isfinite(x) && std::isfinite(y)) {
    if (last_xy_) travel_ += std::hypot(x - last_xy_->first, y - last_xy_->second);
    last_xy_ = std::make_pair(x, y);
  }
  if (driving_) stuck_->addOdometry(msg->header.stamp.toSec(), x, y, yaw);
}

void SituationNodelet::imuCb(const sensor_msgs::Imu::ConstPtr& msg) {
  double roll, pitch;
  rollPitchYaw(msg->orientation, &roll, &pitch);
  const AttitudeSeverity a = attitude_monitor_->evaluate(roll, pitch);
  std::lock_guard<std::mutex> lock(mutex_);
  attitude_ = a;
  pitch_ = std::isfinite(pitch) ? pitch : 0.0;
}

void SituationNodelet::motorCb(const rugbot_msgs::MotorStatus::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  stall_left_ = msg->left_stalled;
  stall_right_ = msg->right_stalled;
  stall_flipper_ = msg->flipper_stalled;
}

bool SituationNodelet::ensureInclined(const std::string& frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (inclined_) return true;
  }
  tf2::Transform mount;
  if (!lookupMount(frame, &mount)) return false;
  double roll, tilt;
  const double yaw = rollPitchYaw(mount.getRotation(), &roll, &tilt);
  if (std::abs(roll) > 0.02 || std::abs(yaw) > 0.02)
    NODELET_WARN("situation: %s is rolled %.3f and yawed %.3f rad in %s; Eq. (1) uses its pitch only",
                 frame.c_str(), roll, yaw, base_frame_.c_str());
  auto hazards = std::make_unique<InclinedLaserHazards>(
      inclined_params_, InclinedLaserMount{mount.getOrigin().z(), tilt});
  NODELET_INFO("situation: inclined laser %s at %.3f m, tilted %.1f deg down (from tf)",
               frame.c_str(), mount.getOrigin().z(), tilt * 180.0 / M_PI);
  // Where its beams meet flat ground, for the ditch markers: x = h / tan(tilt) ahead of it.
  const double h = mount.getOrigin().z();
  const double x = mount.getOrigin().x() + h / std::tan(tilt);
  const double lateral = h / std::sin(tilt);  // y = lateral * tan(a)
  const double a_front = inclined_params_.front_half_angle, a_max = inclined_params_.max_beam_angle;
  std::lock_guard<std::mutex> lock(mutex_);
  if (inclined_) return true;  // another thread made it meanwhile
  layout_.ditch_right = Strip{x, -lateral * std::tan(a_max), -lateral * std::tan(a_front)};
  layout_.ditch_front = Strip{x, -lateral * std::tan(a_front), lateral * std::tan(a_front)};
  layout_.ditch_left = Strip{x, lateral * std::tan(a_front), lateral * std::tan(a_max)};
  hazards->setCalibration(std::move(pending_calibration_));
  inclined_ = std::move(hazards);
  return true;
}

void SituationNodelet::inclinedScanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  checkScan("scan_down", *msg, inclined_beams_, &inclined_problem_);
  if (!ensureInclined(msg->header.frame_id)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const LaserScan scan = fromMsg(*msg);
  const std::size_t calibrated = inclined_->calibration().size();
  if (calibrated != 0 && calibrated != scan.ranges.size())
    NODELET_WARN_THROTTLE(10.0, "situation: the inclined-laser calibration has %zu beams, scan_down %zu: "
                          "not applied; calibrate again", calibrated, scan.ranges.size());
  inclined_hazards_ = scanProblem(scan).empty() ? inclined_->compute(scan, pitch_)
                                                : inclined_->compute(LaserScan(), pitch_);  // blind
  slope_->apply(travel_, &inclined_hazards_);
  inclined_stamp_ = msg->header.stamp;
}

bool SituationNodelet::calibrateCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (driving_) {
      res.message = "the robot is driving: calibrate standing still on flat ground";
      return true;
    }
  }
  // The scans come on a queue of the service's own: waiting for them on the nodelet's queue could
  // wait behind this very callback, when the manager runs both on one thread (then no scan came).
  std::vector<LaserScan> scans;
  std::string frame;
  const auto wanted = static_cast<std::size_t>(calibration_scans_);
  ros::CallbackQueue queue;
  ros::NodeHandle nh(getNodeHandle());
  nh.setCallbackQueue(&queue);
  ros::Subscriber sub = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_down", calibration_scans_, [&](const sensor_msgs::LaserScan::ConstPtr& m) {
        if (scans.size() < wanted) scans.push_back(fromMsg(*m));
        frame = m->header.frame_id;
      });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(calibration_timeout_);
  while (scans.size() < wanted && std::chrono::steady_clock::now() < end && ros::ok())
    queue.callAvailable(ros::WallDuration(0.05));
  sub.shutdown();
  if (scans.size() < wanted) {
    res.message = "only " + std::to_string(scans.size()) + " of " + std::to_string(calibration_scans_) +
                  " scans on scan_down within " + std::to_string(calibration_timeout_) + " s";
    return true;
  }
  if (!ensureInclined(frame)) {
    res.message = "no mount of " + frame + " in tf: cannot calibrate";
    return true;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  std::vector<double> offsets = InclinedLaserHazards::calibrate(*inclined_, scans, pitch_);
  double worst = 0.0;
  for (double c : offsets) worst = std::max(worst, std::abs(c));
  inclined_->setCalibration(std::move(offsets));
  try {
    std::filesystem::create_directories(std::filesystem::path(calibration_file_).parent_path());
    inclined_->saveCalibration(calibration_file_);
  } catch (const std::exception& e) {
    res.message = std::string("calibrated, but not kept: ") + e.what();
    return true;
  }
  res.success = true;
  char text[256];
  std::snprintf(text, sizeof(text), "calibrated %zu beams from %d scans (largest offset %.3f m); saved to ",
                inclined_->calibration().size(), calibration_scans_, worst);
  res.message = text + calibration_file_;
  NODELET_INFO("situation: %s", res.message.c_str());
  return true;
}

void SituationNodelet::updateLayout(const sensor_msgs::LaserScan& front) {
  tf2::Transform mount;
  if (!lookupMount(front.header.frame_id, &mount)) return;
  const double x = mount.getOrigin().x(), y = mount.getOrigin().y(), r = front_params_.d_side_max;
  std::lock_guard<std::mutex> lock(mutex_);
  layout_.obstacle_right = Fan{x, y, angleAt(front, front_params_.f_right_min), angleAt(front, front_params_.f_right_max), r};
  layout_.obstacle_front = Fan{x, y, angleAt(front, front_params_.f_front_min), angleAt(front, front_params_.f_front_max), r};
  layout_.obstacle_left = Fan{x, y, angleAt(front, front_params_.f_left_min), angleAt(front, front_params_.f_left_max), r};
  layout_ready_ = true;
}

void SituationNodelet::frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  checkScan("scan_front", *msg, front_beams_, &front_problem_);
  LaserScan scan = fromMsg(*msg);
  shadeVictims(*msg, &scan);  // takes mutex_ itself
  // A scan that cannot be read is one without valid beams: every sector blocked.
  const FrontSeverities front = front_->compute(scanProblem(scan).empty() ? scan : LaserScan());
  if (front.error)
    NODELET_WARN_THROTTLE(10.0, "situation: scan_front has a sector without valid beams (%zu beams); "
                          "treating it as blocked", msg->ranges.size());
  Situation s = builder_->empty();
  SituationBuilder::applyFrontLaser(front, &s);
  const bool want_markers = markers_pub_.getNumSubscribers() > 0;
  if (want_markers && !layout_ready_) updateLayout(*msg);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (inclined_) {
      // How far the inclined laser's last scan lags this front scan. Negative is the front scan
      // lagging (its ground filter waits for the attitude; 0.4 s seen under load): the inclined
      // laser is alive and its newer view applies.
      const double lag = (msg->header.stamp - inclined_stamp_).toSec();
      if (lag <= inclined_max_age_) {
        SituationBuilder::applyInclinedLaser(inclined_hazards_, &s);
      } else if (lag > inclined_silent_after_) {
        // Fail closed: an inclined laser that has gone silent sees nothing, and ground it does
        // not see may hold a ditch. It counts as blind, as an unreadable scan does: an obstacle
        // ahead and to both sides, so no behaviour drives on into unseen ground.
        SituationBuilder::applyInclinedLaser(inclined_->compute(LaserScan(), pitch_), &s);
        NODELET_WARN_THROTTLE(10.0, "situation: no scan_down for %.2f s: the inclined laser counts as blind (an "
                              "obstacle ahead and to the sides) until it is back", lag);
      } else {
        // A scan or two behind (0.3 s seen at twice real time under load): too old to apply, and
        // the laser is not silent yet.
        NODELET_WARN_THROTTLE(10.0, "situation: scan_down is %.2f s behind scan_front: not applied", lag);
      }
    }
    SituationBuilder::applyStuck(stuck_->stuck(), &s);
    SituationBuilder::applyAttitude(attitude_, &s);
    SituationBuilder::applyStall(stall_left_, stall_right_, stall_flipper_, &s);
    SituationBuilder::applyVictims(victimFlags(victims_, msg->header.stamp.toSec(), victim_params_), &s);
  }
  std_msgs::Header header = msg->header;
  header.frame_id = base_frame_;
  situation_pub_.publish(toMsg(s, header));
  if (want_markers) {
    std::lock_guard<std::mutex> lock(mutex_);
    markers_pub_.publish(situationMarkers(s, layout_, header));
  }
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::SituationNodelet, nodelet::Nodelet)
