// SPDX-License-Identifier: BSD-3-Clause
// Issue 8's target: Situation in to track command out under 1 ms at the 99th percentile. The
// autonomy nodelet, with config/rugbot.yaml's five behaviours, is loaded in this process with
// nodelet::Loader and started; Situations go in one at a time at 100 Hz (each one cycle, ping-pong)
// and are timed until their command arrives. They vary: obstacles of changing severity (Obstacle
// Avoidance), every 10th a Ditch (Back Off), so selection, start/halt and the behaviours all run.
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

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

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

void run(ros::Publisher& out, Timing* t, int count) {
  ros::WallRate r(100.0);
  for (int i = 1; i <= count && ros::ok(); ++i) {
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
              "five behaviours, every 10th with a Ditch");
  run(situation_pub, &timing, 100);  // warm-up
  {
    std::lock_guard<std::mutex> lock(timing.mutex);
    timing.autonomy.clear();
  }
  run(situation_pub, &timing, count);
  run(relay_in_pub, &timing, count);
  std::vector<double> a, b;
  {
    std::lock_guard<std::mutex> lock(timing.mutex);
    a = timing.autonomy;
    b = timing.relay;
  }
  const double a50 = percentile(a, 0.5), a99 = percentile(a, 0.99), b50 = percentile(b, 0.5), b99 = percentile(b, 0.99);
  std::printf("  autonomy   %zu of %d back  median %7.1f us  p99 %7.1f us  (target p99 1000 us: %.1fx under)\n",
              a.size(), count, a50, a99, 1000.0 / a99);
  std::printf("  relay      %zu of %d back  median %7.1f us  p99 %7.1f us  (two hops, no work)\n", b.size(), count,
              b50, b99);
  std::printf("  ratio autonomy / relay: median %.2f  p99 %.2f\n", a50 / b50, a99 / b99);
  loader.clear();
  return a99 < 1000.0 && a.size() >= static_cast<std::size_t>(0.99 * count) ? 0 : 1;
}
