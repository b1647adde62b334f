// SPDX-License-Identifier: BSD-3-Clause
// The Bullet simulator as a nodelet: loads an SDF world, owns /clock, steps the simulator core
// at a fixed rate (real time times real_time_factor, or as fast as possible) and publishes what
// the robot's drivers publish, plus ground truth and events. Everything else is in the core.
#include <atomic>
#include <cstring>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rugbot_common/guarded_callback.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_driver/sim/cube_bridge.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world_loader.h"
#include "rugbot_msgs/Co2.h"
#include "rugbot_msgs/MotorStatus.h"
#include "rugbot_msgs/SimEvent.h"
#include "rugbot_msgs/SimVictimArray.h"
#include "rugbot_msgs/TrackCommand.h"

namespace rugbot_driver {

using rugbot_common::guarded;

namespace {

geometry_msgs::Quaternion toMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

void readLaser(const ros::NodeHandle& nh, const std::string& ns, sim::LaserParams* p) {
  nh.param(ns + "/beams", p->beams, p->beams);
  nh.param(ns + "/angle_min", p->angle_min, p->angle_min);
  nh.param(ns + "/angle_max", p->angle_max, p->angle_max);
  nh.param(ns + "/range_min", p->range_min, p->range_min);
  nh.param(ns + "/range_max", p->range_max, p->range_max);
  nh.param(ns + "/rate", p->rate, p->rate);
  nh.param(ns + "/noise_floor", p->noise_floor, p->noise_floor);
  nh.param(ns + "/noise_fraction", p->noise_fraction, p->noise_fraction);
}

void readDepth(const ros::NodeHandle& nh, const std::string& ns, sim::DepthCameraParams* p) {
  nh.param(ns + "/width", p->width, p->width);
  nh.param(ns + "/height", p->height, p->height);
  nh.param(ns + "/horizontal_fov", p->horizontal_fov, p->horizontal_fov);
  nh.param(ns + "/vertical_fov", p->vertical_fov, p->vertical_fov);
  nh.param(ns + "/range_max", p->range_max, p->range_max);
  nh.param(ns + "/rate", p->rate, p->rate);
}

void readImage(const ros::NodeHandle& nh, const std::string& ns, sim::ImageCameraParams* p) {
  nh.param(ns + "/width", p->width, p->width);
  nh.param(ns + "/height", p->height, p->height);
  nh.param(ns + "/horizontal_fov", p->horizontal_fov, p->horizontal_fov);
  nh.param(ns + "/rate", p->rate, p->rate);
  nh.param(ns + "/noise", p->noise, p->noise);
}

}  // namespace

/** One simulated robot's ROS side: its namespace, frames, publishers and pending command. */
struct RobotIo {
  std::string ns;      // its namespace: "" for a lone robot, "robot2" for the second of several
  std::string prefix;  // of its frames: "" or "robot2/"
  std::string frame(const std::string& f) const { return prefix + f; }

  TrackSpeeds pending;  // guarded by SimulatorNodelet::mutex_
  double flipper = 0.0;  // the flipper angle after the last step
  bool have_pending = false;

  ros::Subscriber track_cmd_sub, cmd_vel_sub;
  ros::Publisher scan_front, scan_down, imu, odom, joints, motors, swissranger, stereo, camera, thermal, co2, truth,
      events;
};

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override;
  void loop();
  void publish(size_t robot, const sim::SimOutput& o);
  void publishVictims(const sim::SimOutput& o);
  void publishScan(ros::Publisher& pub, const std::string& frame, const sim::LaserParams& p,
                   const std::vector<float>& ranges, const ros::Time& stamp);
  void publishCloud(ros::Publisher& pub, const std::string& frame, const sim::DepthFrame& f, const ros::Time& stamp);
  void setCommand(size_t robot, const TrackSpeeds& s);
  void advertise(ros::NodeHandle nh, size_t robot);
  void publishWorldMarkers();
  void publishStarts(const std::string& anchor_frame);
  ros::Time stamp(double sim_time) const { return ros::Time(1.0 + sim_time); }  // 0 means "no time" in ROS

  std::unique_ptr<sim::Simulator> sim_;
  double real_time_factor_ = 1.0;
  std::string odom_frame_ = "odom", base_frame_ = "base_link", world_frame_ = "world";

  std::mutex mutex_;  // guards the robots' pending commands and flipper angles
  std::vector<RobotIo> robots_;
  std::vector<Eigen::Isometry3d> starts_;  // each robot's, base_link in the world

  ros::Publisher clock_pub_, victims_pub_, world_markers_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_pub_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_pub_;
  std::unique_ptr<sim::CubeBridge> bridge_;  // hardware in the loop: commands come through the Cube
  std::thread thread_;
  std::atomic<bool> running_{false};
};

void SimulatorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  std::string world_file, urdf;
  pnh.param<std::string>("world", world_file, "");
  pnh.param("real_time_factor", real_time_factor_, real_time_factor_);
  pnh.param("odom_frame", odom_frame_, odom_frame_);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("world_frame", world_frame_, world_frame_);

  sim::SimulatorParams p;
  int seed = static_cast<int>(p.seed);
  pnh.param("seed", seed, seed);
  p.seed = static_cast<uint32_t>(seed);
  pnh.param("physics_rate", p.physics_rate, p.physics_rate);
  pnh.param("cameras", p.cameras, p.cameras);
  pnh.param("cmd_timeout", p.cmd_timeout, p.cmd_timeout);
  pnh.param("odom_rate", p.odom_rate, p.odom_rate);
  pnh.param("motor_rate", p.motor_rate, p.motor_rate);
  pnh.param("imu/rate", p.imu.rate, p.imu.rate);
  pnh.param("co2/rate", p.co2.rate, p.co2.rate);
  readLaser(pnh, "front_laser", &p.front_laser);
  readLaser(pnh, "down_laser", &p.down_laser);
  readDepth(pnh, "swissranger", &p.swissranger);
  readDepth(pnh, "stereo", &p.stereo);
  readImage(pnh, "webcam", &p.webcam);
  readImage(pnh, "thermal", &p.thermal);
  pnh.param("robot/mass", p.robot.mass, p.robot.mass);
  pnh.param("robot/max_track_speed", p.robot.max_track_speed, p.robot.max_track_speed);
  pnh.param("robot/track_friction", p.robot.track_friction, p.robot.track_friction);

  try {
    if (world_file.empty()) throw std::invalid_argument("parameter ~world (an SDF world file) is not set");
    if (!(real_time_factor_ >= 0.0)) throw std::invalid_argument("real_time_factor must be >= 0 (0: as fast as possible)");
    if (!nh.getParam("robot_description", urdf) && !ros::param::get("/robot_description", urdf))
      throw std::invalid_argument("robot_description (the URDF, for the sensor mounts) is not set");
    p.mounts = sim::mountsFromUrdf(urdf, base_frame_);
    std::vector<std::string> warnings;
    sim::World world = sim::loadWorld(world_file, &warnings);
    for (const auto& w : warnings) NODELET_WARN("simulator: %s", w.c_str());
    int robots = 1;
    pnh.param("robots", robots, robots);
    if (robots < 1 || robots > 8) throw std::invalid_argument("robots must be in [1, 8]");
    // Robot k of several lives in namespace robot<k+1>, its frames prefixed "robot<k+1>/"; a lone
    // robot in the node's namespace with plain frames. Start poses: ~<ns>/start_x, start_y,
    // start_yaw (the first robot also takes ~start_x...), else the world's, the others beside it.
    auto given = [&](const std::string& key, Eigen::Isometry3d* start) {
      double x, y, yaw;
      if (!pnh.getParam(key + "start_x", x) || !pnh.getParam(key + "start_y", y)) return false;
      pnh.param(key + "start_yaw", yaw, 0.0);
      *start = Eigen::Translation3d(x, y, world.robot_start.translation().z()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
      return true;
    };
    for (int k = 0; k < robots; ++k) {
      RobotIo io;
      io.ns = robots > 1 ? "robot" + std::to_string(k + 1) : "";
      io.prefix = io.ns.empty() ? "" : io.ns + "/";
      Eigen::Isometry3d start = world.robot_start;
      if (!given(io.prefix, &start) && !(k == 0 && given("", &start)) && k > 0) {
        start = starts_[0] * Eigen::Translation3d(0.0, -0.8 * k, 0.0);  // in a row to the first one's right
        NODELET_WARN("simulator: no ~%sstart_x/start_y: %s starts 0.8 m to the right of the one before",
                     io.prefix.c_str(), io.ns.c_str());
      }
      starts_.push_back(start);
      robots_.push_back(io);
    }
    if (robots > 1 && pnh.hasParam("cube_link")) throw std::invalid_argument("hardware in the loop (cube_link) drives one robot only");
    NODELET_INFO("simulator: world '%s' (%zu bodies, %zu victims) from %s, %d robot%s, seed %u, real-time factor %g%s",
                 world.name.c_str(), world.bodies.size(), world.victims.size(), world_file.c_str(), robots,
                 robots > 1 ? "s" : "", p.seed, real_time_factor_, p.cameras ? "" : ", cameras off");
    sim_ = std::make_unique<sim::Simulator>(std::move(world), p, starts_);
  } catch (const std::exception& e) {
    NODELET_FATAL("simulator: %s; nothing is simulated", e.what());
    return;
  }

  clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  victims_pub_ = nh.advertise<rugbot_msgs::SimVictimArray>("sim/victims", 1, true);
  world_markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("sim/world_markers", 1, true);
  for (size_t k = 0; k < robots_.size(); ++k) advertise(ros::NodeHandle(nh, robots_[k].ns), k);
  publishWorldMarkers();
  tf_pub_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  if (robots_.size() > 1) {
    std::string anchor;
    pnh.param<std::string>("start_frame", anchor, "map");
    publishStarts(anchor);
  }
  std::string cube_link;
  pnh.param<std::string>("cube_link", cube_link, "");
  if (!cube_link.empty()) {
    try {
      bridge_ = std::make_unique<sim::CubeBridge>(cube_link);
    } catch (const std::exception& e) {
      NODELET_FATAL("simulator: no Cube firmware: %s; nothing is simulated", e.what());
      return;
    }
    NODELET_INFO("simulator: hardware in the loop, the Cube's firmware on %s (linked from %s); track_cmd "
                 "goes through the Cube driver", bridge_->slavePath().c_str(), cube_link.c_str());
    running_ = true;
    thread_ = std::thread(&SimulatorNodelet::loop, this);
    return;
  }
  for (size_t k = 0; k < robots_.size(); ++k) {
    ros::NodeHandle rnh(nh, robots_[k].ns);
    RobotIo& r = robots_[k];
    r.track_cmd_sub = rnh.subscribe<rugbot_msgs::TrackCommand>(
        "track_cmd", 1, guarded("simulator: " + r.prefix + "track_cmd", [this, k](const rugbot_msgs::TrackCommand::ConstPtr& m) {
          setCommand(k, TrackSpeeds{m->left, m->right, m->flipper});
        }));
    r.cmd_vel_sub = rnh.subscribe<geometry_msgs::Twist>("cmd_vel", 1, guarded("simulator: " + r.prefix + "cmd_vel", [this, k](const geometry_msgs::Twist::ConstPtr& m) {
      // A Twist says nothing of the flippers: they stay where they are.
      std::lock_guard<std::mutex> lock(mutex_);
      robots_[k].pending = sim_->drive().fromTwist(BodyTwist{m->linear.x, m->angular.z}, robots_[k].flipper);
      robots_[k].have_pending = true;
    }));
  }
  running_ = true;
  thread_ = std::thread(&SimulatorNodelet::loop, this);
}

void SimulatorNodelet::advertise(ros::NodeHandle nh, size_t robot) {
  RobotIo& r = robots_[robot];
  r.scan_front = nh.advertise<sensor_msgs::LaserScan>("scan_front", 10);
  r.scan_down = nh.advertise<sensor_msgs::LaserScan>("scan_down", 10);
  r.imu = nh.advertise<sensor_msgs::Imu>("imu/data", 50);
  r.odom = nh.advertise<nav_msgs::Odometry>("odom", 20);
  r.joints = nh.advertise<sensor_msgs::JointState>("joint_states", 20);
  r.motors = nh.advertise<rugbot_msgs::MotorStatus>("motor_status", 20);
  r.swissranger = nh.advertise<sensor_msgs::PointCloud2>("swissranger/points", 2);
  r.stereo = nh.advertise<sensor_msgs::PointCloud2>("stereo/points", 2);
  r.camera = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
  r.thermal = nh.advertise<sensor_msgs::Image>("thermal/image_raw", 2);
  r.co2 = nh.advertise<rugbot_msgs::Co2>("co2", 5);
  r.truth = nh.advertise<nav_msgs::Odometry>("sim/ground_truth", 20);
  r.events = nh.advertise<rugbot_msgs::SimEvent>("sim/events", 50);
}

void SimulatorNodelet::publishWorldMarkers() {
  // The arena for rviz, drawn in the odom frame as if odometry were perfect: odom starts at the
  // robot's start pose, and odometry drift shows as the scans sliding off the walls.
  // Several robots: in the world frame, which tf ties to each robot's map.
  visualization_msgs::MarkerArray array;
  const bool several = robots_.size() > 1;
  const Eigen::Isometry3d start_inv = several ? Eigen::Isometry3d::Identity() : starts_[0].inverse();
  int id = 0;
  for (const sim::Body& b : sim_->world().bodies) {
    visualization_msgs::Marker m;
    m.header.frame_id = several ? world_frame_ : odom_frame_;
    m.ns = "arena";
    m.id = id++;
    m.action = visualization_msgs::Marker::ADD;
    const Eigen::Isometry3d pose = start_inv * b.pose;
    m.pose.position.x = pose.translation().x();
    m.pose.position.y = pose.translation().y();
    m.pose.position.z = pose.translation().z();
    m.pose.orientation = toMsg(Eigen::Quaterniond(pose.rotation()));
    m.color.r = b.surface.color.x();
    m.color.g = b.surface.color.y();
    m.color.b = b.surface.color.z();
    m.color.a = 1.0;
    switch (b.shape.type) {
      case sim::Shape::Type::Box:
        m.type = visualization_msgs::Marker::CUBE;
        m.scale.x = b.shape.size.x();
        m.scale.y = b.shape.size.y();
        m.scale.z = b.shape.size.z();
        break;
      case sim::Shape::Type::Cylinder:
        m.type = visualization_msgs::Marker::CYLINDER;
        m.scale.x = m.scale.y = 2 * b.shape.radius;
        m.scale.z = b.shape.length;
        break;
      case sim::Shape::Type::Sphere:
        m.type = visualization_msgs::Marker::SPHERE;
        m.scale.x = m.scale.y = m.scale.z = 2 * b.shape.radius;
        break;
      case sim::Shape::Type::Plane:
        continue;  // rviz's grid stands for the floor
      case sim::Shape::Type::Mesh:
        m.type = visualization_msgs::Marker::TRIANGLE_LIST;
        m.scale.x = m.scale.y = m.scale.z = 1.0;
        for (const auto& t : b.shape.triangles)
          for (int k = 0; k < 3; ++k) {
            geometry_msgs::Point p;
            p.x = b.shape.vertices[t[k]].x();
            p.y = b.shape.vertices[t[k]].y();
            p.z = b.shape.vertices[t[k]].z();
            m.points.push_back(p);
          }
        break;
    }
    array.markers.push_back(m);
  }
  world_markers_pub_.publish(array);
}

void SimulatorNodelet::publishStarts(const std::string& anchor_frame) {
  // Several robots need one frame to share what they find: the operator knows where each one was
  // put down, so world -> <robot>/map (each SLAM's map starts at its robot's start pose) is static.
  static_tf_pub_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  std::vector<geometry_msgs::TransformStamped> starts;
  for (size_t k = 0; k < robots_.size(); ++k) {
    const Eigen::Isometry3d& pose = starts_[k];
    const double yaw = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp(0.0);
    t.header.frame_id = world_frame_;
    t.child_frame_id = robots_[k].frame(anchor_frame);
    t.transform.translation.x = pose.translation().x();
    t.transform.translation.y = pose.translation().y();
    t.transform.rotation = toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    starts.push_back(t);
  }
  static_tf_pub_->sendTransform(starts);
}

void SimulatorNodelet::setCommand(size_t robot, const TrackSpeeds& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  robots_[robot].pending = s;
  robots_[robot].have_pending = true;
}

void SimulatorNodelet::loop() {
  // Commands are applied between steps, so a run depends only on the command sequence.
  const double dt = 1.0 / sim_->params().physics_rate;
  auto next = std::chrono::steady_clock::now();
  while (running_ && ros::ok()) {
    if (bridge_) sim_->command(bridge_->beforeStep());  // the firmware drives the motors
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (size_t k = 0; k < robots_.size(); ++k) {
        RobotIo& r = robots_[k];
        if (!r.have_pending) continue;
        if (sim_->command(k, r.pending))
          NODELET_WARN_THROTTLE(5.0, "simulator: %scommand (%g, %g, %g) clamped to the robot's limits", r.prefix.c_str(),
                                r.pending.left, r.pending.right, r.pending.flipper);
        r.have_pending = false;
      }
    }
    try {
      const sim::SimOutput& o = sim_->step();
      if (bridge_) bridge_->afterStep(o.robot, dt, o.time);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (size_t k = 0; k < robots_.size(); ++k) robots_[k].flipper = sim_->output(k).robot.flipper;
      }
      rosgraph_msgs::Clock clock;
      clock.clock = stamp(o.time);
      clock_pub_.publish(clock);
      for (size_t k = 0; k < robots_.size(); ++k) publish(k, sim_->output(k));
      if (o.odom) publishVictims(o);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "simulator: step failed: %s", e.what());
    }
    if (real_time_factor_ > 0.0) {
      next += std::chrono::nanoseconds(static_cast<int64_t>(1e9 * dt / real_time_factor_));
      std::this_thread::sleep_until(next);
    }
  }
}

void SimulatorNodelet::publishScan(ros::Publisher& pub, const std::string& frame, const sim::LaserParams& p,
                                   const std::vector<float>& ranges, const ros::Time& stamp) {
  sensor_msgs::LaserScanPtr msg(new sensor_msgs::LaserScan);
  msg->header.stamp = stamp;
  msg->header.frame_id = frame;
  msg->angle_min = static_cast<float>(p.angle_min);
  msg->angle_max = static_cast<float>(p.angle_max);
  msg->angle_increment = static_cast<float>(p.increment());
  msg->scan_time = static_cast<float>(1.0 / sim_->effectiveRate(p.rate));
  msg->time_increment = 0.0f;  // every beam is cast at the scan's instant
  msg->range_min = static_cast<float>(p.range_min);
  msg->range_max = static_cast<float>(p.range_max);
  msg->ranges = ranges;
  pub.publish(msg);
}

void SimulatorNodelet::publishCloud(ros::Publisher& pub, const std::string& frame, const sim::DepthFrame& f,
                                    const ros::Time& stamp) {
  sensor_msgs::PointCloud2Ptr msg(new sensor_msgs::PointCloud2);
  msg->header.stamp = stamp;
  msg->header.frame_id = frame;
  sensor_msgs::PointCloud2Modifier mod(*msg);
  mod.setPointCloud2FieldsByString(1, "xyz");
  msg->height = static_cast<uint32_t>(f.height);
  msg->width = static_cast<uint32_t>(f.width);
  mod.resize(static_cast<size_t>(f.width) * f.height);
  msg->height = static_cast<uint32_t>(f.height);  // resize() flattens; keep it organised
  msg->width = static_cast<uint32_t>(f.width);
  msg->row_step = msg->width * msg->point_step;
  msg->is_dense = false;
  sensor_msgs::PointCloud2Iterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
  for (const auto& p : f.points) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x;
    ++y;
    ++z;
  }
  pub.publish(msg);
}

void SimulatorNodelet::publish(size_t robot, const sim::SimOutput& o) {
  RobotIo& r = robots_[robot];
  const ros::Time now = stamp(o.time);
  // In hardware-in-the-loop mode the Cube driver publishes odometry, tf, joints and motors.
  const bool base_topics = !bridge_;
  if (o.odom && base_topics) {
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = now;
    tf.header.frame_id = r.frame(odom_frame_);
    tf.child_frame_id = r.frame(base_frame_);
    tf.transform.translation.x = o.odometry.x;
    tf.transform.translation.y = o.odometry.y;
    tf.transform.rotation = toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(o.odometry.yaw, Eigen::Vector3d::UnitZ())));
    tf_pub_->sendTransform(tf);
    nav_msgs::Odometry odom;
    odom.header = tf.header;
    odom.child_frame_id = r.frame(base_frame_);
    odom.pose.pose.position.x = o.odometry.x;
    odom.pose.pose.position.y = o.odometry.y;
    odom.pose.pose.orientation = tf.transform.rotation;
    odom.twist.twist.linear.x = o.odometry.linear;
    odom.twist.twist.angular.z = o.odometry.angular;
    r.odom.publish(odom);

    sensor_msgs::JointState js;
    js.header.stamp = now;
    js.name = {"flipper_left_joint", "flipper_right_joint"};
    js.position = {o.robot.flipper, o.robot.flipper};
    r.joints.publish(js);
  }
  if (o.odom) {
    nav_msgs::Odometry truth;
    truth.header.stamp = now;
    truth.header.frame_id = world_frame_;
    truth.child_frame_id = r.frame(base_frame_);
    const Eigen::Vector3d t = o.robot.pose.translation();
    truth.pose.pose.position.x = t.x();
    truth.pose.pose.position.y = t.y();
    truth.pose.pose.position.z = t.z();
    truth.pose.pose.orientation = toMsg(Eigen::Quaterniond(o.robot.pose.rotation()));
    const Eigen::Matrix3d rot = o.robot.pose.rotation();
    const Eigen::Vector3d v = rot.transpose() * o.robot.linear_velocity, w = rot.transpose() * o.robot.angular_velocity;
    truth.twist.twist.linear.x = v.x();
    truth.twist.twist.linear.y = v.y();
    truth.twist.twist.linear.z = v.z();
    truth.twist.twist.angular.x = w.x();
    truth.twist.twist.angular.y = w.y();
    truth.twist.twist.angular.z = w.z();
    r.truth.publish(truth);
  }
  if (o.imu) {
    sensor_msgs::Imu imu;
    imu.header.stamp = now;
    imu.header.frame_id = r.frame("imu_link");
    imu.orientation = toMsg(o.imu_sample.orientation);
    imu.angular_velocity.x = o.imu_sample.angular_velocity.x();
    imu.angular_velocity.y = o.imu_sample.angular_velocity.y();
    imu.angular_velocity.z = o.imu_sample.angular_velocity.z();
    imu.linear_acceleration.x = o.imu_sample.linear_acceleration.x();
    imu.linear_acceleration.y = o.imu_sample.linear_acceleration.y();
    imu.linear_acceleration.z = o.imu_sample.linear_acceleration.z();
    const auto& ip = sim_->params().imu;
    for (int i : {0, 4}) imu.orientation_covariance[i] = ip.orientation_noise * ip.orientation_noise;
    imu.orientation_covariance[8] = 0.01;  // heading drifts
    for (int i : {0, 4, 8}) {
      imu.angular_velocity_covariance[i] = ip.gyro_noise * ip.gyro_noise;
      imu.linear_acceleration_covariance[i] = ip.accel_noise * ip.accel_noise;
    }
    r.imu.publish(imu);
  }
  if (o.motor && base_topics) {
    rugbot_msgs::MotorStatus m;
    m.header.stamp = now;
    m.left_current = static_cast<float>(o.motors.left.current);
    m.right_current = static_cast<float>(o.motors.right.current);
    m.flipper_current = static_cast<float>(o.motors.flipper_current);
    m.left_stalled = o.motors.left.stalled;
    m.right_stalled = o.motors.right.stalled;
    m.flipper_stalled = false;
    m.battery_voltage = static_cast<float>(o.motors.battery_voltage);
    r.motors.publish(m);
  }
  if (o.front_scan) publishScan(r.scan_front, r.frame("laser_front"), sim_->params().front_laser, o.front_ranges, now);
  if (o.down_scan) publishScan(r.scan_down, r.frame("laser_down"), sim_->params().down_laser, o.down_ranges, now);
  if (o.swissranger && r.swissranger.getNumSubscribers())
    publishCloud(r.swissranger, r.frame("swissranger_link"), o.swissranger_frame, now);
  if (o.stereo && r.stereo.getNumSubscribers()) publishCloud(r.stereo, r.frame("stereo_link"), o.stereo_frame, now);
  if (o.webcam) {
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = now;
    img->header.frame_id = r.frame("camera_link");
    img->width = o.webcam_frame.width;
    img->height = o.webcam_frame.height;
    img->encoding = "rgb8";
    img->step = 3 * img->width;
    img->data = o.webcam_frame.rgb;
    r.camera.publish(img);
  }
  if (o.thermal) {
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = now;
    img->header.frame_id = r.frame("thermal_link");
    img->width = o.thermal_frame.width;
    img->height = o.thermal_frame.height;
    img->encoding = "32FC1";
    img->step = 4 * img->width;
    img->data.resize(img->step * img->height);
    std::memcpy(img->data.data(), o.thermal_frame.celsius.data(), img->data.size());
    r.thermal.publish(img);
  }
  if (o.co2) {
    rugbot_msgs::Co2 c;
    c.header.stamp = now;
    c.header.frame_id = r.frame("co2_link");
    c.ppm = static_cast<float>(o.co2_ppm);
    r.co2.publish(c);
  }
  for (const auto& e : o.events) {
    rugbot_msgs::SimEvent m;
    m.header.stamp = stamp(e.time);
    m.header.frame_id = world_frame_;
    m.type = static_cast<uint8_t>(e.type);
    m.what = e.what;
    m.height = static_cast<float>(e.height);
    r.events.publish(m);
    NODELET_INFO("simulator: %s%s %s at t = %.2f s%s", r.prefix.c_str(), sim::eventName(e.type), e.what.c_str(), e.time,
                 e.type == sim::SimEvent::Type::Fall ? (" of " + std::to_string(e.height) + " m").c_str() : "");
  }
}

void SimulatorNodelet::publishVictims(const sim::SimOutput& o) {
  const ros::Time now = stamp(o.time);
  // Victims move; the latched list is refreshed at the odometry rate.
  rugbot_msgs::SimVictimArray va;
  va.header.stamp = now;
  va.header.frame_id = world_frame_;
  for (size_t i = 0; i < sim_->world().victims.size(); ++i) {
    const sim::Victim& v = sim_->world().victims[i];
    rugbot_msgs::SimVictim m;
    m.id = static_cast<uint32_t>(v.id);
    m.name = v.name;
    m.position.x = o.victims[i].x();
    m.position.y = o.victims[i].y();
    m.position.z = o.victims[i].z();
    m.temperature = static_cast<float>(v.temperature);
    m.motion = static_cast<float>(v.motion);
    m.co2 = static_cast<float>(v.co2);
    va.victims.push_back(m);
  }
  victims_pub_.publish(va);
}

}  // namespace rugbot_driver

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_driver::SimulatorNodelet, nodelet::Nodelet)
