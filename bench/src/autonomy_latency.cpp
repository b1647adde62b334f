// SPDX-License-Identifier: BSD-3-Clause
// Issue 8's target: Situation in to track command out under 1 ms at the 99th percentile. The
// autonomy nodelet, with config/rugbot.yaml's behaviours, is loaded in this process with
// nodelet::Loader and started; Situations go in one at a time at 100 Hz (each one cycle, ping-pong)
// and are timed until their command arrives. They vary: obstacles of changing severity (Obstacle
// Avoidance), every 10th a Ditch (Back Off), so selection, start/halt and the behaviours all run.
// Every 10th also brings a 682-beam scan of a room, as the laser's 10 Hz would, so the collision
// guard checks every command against what it remembers of them.
// The baseline in the same run is a relay doing no work over the same two hops.
// Needs a ROS master with config/rugbot.yaml loaded (scripts/bench does both).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "latency_report.h"

using Clock = std::chrono::steady_clock;

namespace {

struct Timing {
  std::mutex mutex;
  Clock::time_point sent;
  bool waiting = false;
  std::vector<double> autonomy, relay;
  void arrived(std::vector<double>* latency) {
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex);
    if (!waiting) return;  // a watchdog cycle, not an answer
    waiting = false;
    latency->push_back(std::chrono::duration<double, std::micro>(now - sent).count());
  }
};

rugbot_msgs::Situation::Ptr situation(int i) {
  rugbot_msgs::Situation::Ptr s(new rugbot_msgs::Situation);
  s->header.stamp = ros::Time::now();
  s->flags.resize(rugbot_msgs::SituationFlag::NUM_FLAGS);
  for (std::size_t k = 0; k < s->flags.size(); ++k) s->flags[k].type = k;
  auto& o = s->flags[rugbot_msgs::SituationFlag::OBSTACLE];
  o.set = true;
  o.priority = 0.5;
  o.directional[0] = static_cast<float>(0.5 + 0.4 * std::sin(i * 0.1));
  o.directional[1] = static_cast<float>(0.3 + 0.3 * std::cos(i * 0.07));
  o.directional[2] = 0.2f;
  if (i % 10 == 0) {
    auto& d = s->flags[rugbot_msgs::SituationFlag::DITCH];
    d.set = true;
    d.priority = 0.9;
    d.directional[0] = 0.8f;
  }
  return s;
}

sensor_msgs::LaserScan::Ptr roomScan() {
  sensor_msgs::LaserScan::Ptr s(new sensor_msgs::LaserScan);
  s->header.frame_id = "laser_front";
  s->header.stamp = ros::Time::now();
  s->angle_min = static_cast<float>(-2.0943951);
  s->angle_max = static_cast<float>(2.0943951);
  s->angle_increment = static_cast<float>(4.1887902 / 681);
  s->range_min = 0.02f;
  s->range_max = 5.6f;
  for (int i = 0; i < 682; ++i) {  // a 2 m wide corridor, closed 1.5 m ahead
    const double a = s->angle_min + i * static_cast<double>(s->angle_increment);
    const double side = std::abs(std::sin(a)) > 1e-3 ? 1.0 / std::abs(std::sin(a)) : 1e9;
    const double end = std::cos(a) > 1e-3 ? 1.5 / std::cos(a) : 1e9;
    s->ranges.push_back(static_cast<float>(std::min({side, end, 5.5})));
  }
  return s;
}

void run(ros::Publisher& out, ros::Publisher* scans, Timing* t, int count) {
  ros::WallRate r(100.0);
  for (int i = 1; i <= count && ros::ok(); ++i) {
    if (scans && i % 10 == 0) scans->publish(roomScan());
    auto s = situation(i);
    {
      std::lock_guard<std::mutex> lock(t->mutex);
      t->sent = Clock::now();
      t->waiting = true;
    }
    out.publish(s);
    r.sleep();
  }
  ros::WallDuration(0.2).sleep();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "autonomy_latency", ros::init_options::AnonymousName);
  if (!ros::master::check() || !ros::param::has("/autonomy/behaviours")) {
    std::fprintf(stderr, "autonomy_latency: needs a ROS master with config/rugbot.yaml loaded (run it through scripts/bench)\n");
    return 2;
  }
  const int count = argc > 1 ? std::atoi(argv[1]) : 2000;
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();

  nodelet::Loader loader(false);
  if (!loader.load("/autonomy", "rugbot_autonomy/autonomy", {}, {})) {
    std::fprintf(stderr, "autonomy_latency: cannot load rugbot_autonomy/autonomy\n");
    return 2;
  }
  ros::Publisher situation_pub = nh.advertise<rugbot_msgs::Situation>("situation", 10);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("odom", 10);
  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("scan_front", 10);
  tf2_ros::StaticTransformBroadcaster tf;  // the laser's mount of urdf/rugbot.urdf
  geometry_msgs::TransformStamped mount;
  mount.header.frame_id = "base_link";
  mount.child_frame_id = "laser_front";
  mount.transform.translation.x = 0.20;
  mount.transform.translation.z = 0.40;
  mount.transform.rotation.w = 1.0;
  tf.sendTransform(mount);
  ros::Publisher relay_in_pub = nh.advertise<rugbot_msgs::Situation>("relay_situation", 10);
  ros::Publisher relay_out = nh.advertise<rugbot_msgs::TrackCommand>("relay_cmd", 10);

  Timing timing;
  ros::Subscriber cmd_sub = nh.subscribe<rugbot_msgs::TrackCommand>(
      "track_cmd", 10, [&](const rugbot_msgs::TrackCommand::ConstPtr&) { timing.arrived(&timing.autonomy); },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber relay_sub = nh.subscribe<rugbot_msgs::Situation>(
      "relay_situation", 10, [&](const rugbot_msgs::Situation::ConstPtr& m) {
        rugbot_msgs::TrackCommand::Ptr c(new rugbot_msgs::TrackCommand);
        c->header = m->header;
        relay_out.publish(c);
      });
  ros::Subscriber relay_back = nh.subscribe<rugbot_msgs::TrackCommand>(
      "relay_cmd", 10, [&](const rugbot_msgs::TrackCommand::ConstPtr&) { timing.arrived(&timing.relay); });
  nav_msgs::Odometry odom;
  odom.pose.pose.orientation.w = 1.0;
  odom_pub.publish(odom);
  ros::WallDuration(0.5).sleep();  // connections
  std_srvs::Trigger start;
  if (!ros::service::call("autonomy/start", start)) {
    std::fprintf(stderr, "autonomy_latency: autonomy/start failed\n");
    return 2;
  }

  std::printf("autonomy_latency: %d Situations at 100 Hz through nodelet::Loader (zero-copy), %s\n", count,
              "every 10th with a Ditch and a scan");
  for (int i = 0; i < 100; ++i) {  // 10 s of scans: the guard's memory full
    scan_pub.publish(roomScan());
    ros::WallDuration(0.002).sleep();
  }
  run(situation_pub, &scan_pub, &timing, 100);  // warm-up
  {
    std::lock_guard<std::mutex> lock(timing.mutex);
    timing.autonomy.clear();
  }
  run(situation_pub, &scan_pub, &timing, count);
  run(relay_in_pub, nullptr, &timing, count);
  std::vector<double> a, b;
  {
    std::lock_guard<std::mutex> lock(timing.mutex);
    a = timing.autonomy;
    b = timing.relay;
  }
  const bool ok = rugbot_bench::reportAgainstRelay("autonomy", a, b, count, 1000.0);
  loader.clear();
  return ok ? 0 : 1;
}
