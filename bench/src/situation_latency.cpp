// SPDX-License-Identifier: BSD-3-Clause
// Issue 5's pipeline target: scan in to Situation out through the nodelet manager under 1 ms
// at the 99th percentile. The situation nodelet is loaded in this process with nodelet::Loader
// (what a manager runs), fed zero-copy scan pairs at 100 Hz, and timed from publish to the
// Situation's arrival. The baseline in the same run is a relay that does no work: the same
// scans through the same two hops (publisher -> subscriber -> publisher -> subscriber).
// Needs a ROS master (scripts/bench starts a private one).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>
#include <rugbot_msgs/Situation.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "latency_report.h"

using Clock = std::chrono::steady_clock;

namespace {

constexpr int kBeams = 682;

sensor_msgs::LaserScan::Ptr scan(const char* frame, bool inclined, uint32_t id) {
  sensor_msgs::LaserScan::Ptr s(new sensor_msgs::LaserScan);
  s->header.frame_id = frame;
  s->header.stamp = ros::Time(id, 0);  // the id that finds the publish time again
  s->angle_min = static_cast<float>(-2.0943951);
  s->angle_max = static_cast<float>(2.0943951);
  s->angle_increment = static_cast<float>(4.1887902 / (kBeams - 1));
  s->range_min = 0.02f;
  s->range_max = 5.6f;
  s->ranges.resize(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double a = s->angle_min + i * static_cast<double>(s->angle_increment);
    const double c = std::cos(a) * std::sin(77.0 * M_PI / 180.0);
    s->ranges[i] = inclined ? (c > 0.05 ? static_cast<float>(0.40 / c) : INFINITY)
                            : static_cast<float>(std::min(5.5, std::abs(0.6 / std::sin(a))));
  }
  return s;
}

/** Publish times by id, shared by everything that comes back, and the latencies [us] of each. */
struct Timing {
  std::mutex mutex;
  std::vector<Clock::time_point> sent;
  std::vector<double> situation, relay;
  void arrived(uint32_t id, std::vector<double>* latency) {
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(mutex);
    if (id < sent.size()) latency->push_back(std::chrono::duration<double, std::micro>(now - sent[id]).count());
  }
};

/** Sends `count` scan pairs at `rate` and waits for what comes back. */
void run(ros::Publisher& front, ros::Publisher& down, Timing* t, int count, double rate) {
  {
    std::lock_guard<std::mutex> lock(t->mutex);
    t->sent.assign(count + 1, Clock::time_point());
    t->situation.clear();
    t->relay.clear();
  }
  ros::WallRate r(rate);
  for (int i = 1; i <= count && ros::ok(); ++i) {
    auto d = scan("laser_down", true, i);
    auto f = scan("laser_front", false, i);
    down.publish(d);
    {
      std::lock_guard<std::mutex> lock(t->mutex);
      t->sent[i] = Clock::now();
    }
    front.publish(f);
    r.sleep();
  }
  ros::WallDuration(0.2).sleep();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "situation_latency", ros::init_options::AnonymousName);
  if (!ros::master::check()) {
    std::fprintf(stderr, "situation_latency: no ROS master at %s (run it through scripts/bench)\n",
                 ros::master::getURI().c_str());
    return 2;
  }
  const int count = argc > 1 ? std::atoi(argv[1]) : 2000;
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // The mounts of urdf/rugbot.urdf, as robot_state_publisher would send them.
  tf2_ros::StaticTransformBroadcaster tf;
  std::vector<geometry_msgs::TransformStamped> mounts(2);
  for (auto& m : mounts) m.header.frame_id = "base_link";
  mounts[0].child_frame_id = "laser_front";
  mounts[0].transform.translation.x = 0.20;
  mounts[0].transform.translation.z = 0.40;
  mounts[0].transform.rotation.w = 1.0;
  mounts[1].child_frame_id = "laser_down";
  mounts[1].transform.translation.x = 0.24;
  mounts[1].transform.translation.z = 0.40;
  tf2::Quaternion q;
  q.setRPY(0.0, 77.0 * M_PI / 180.0, 0.0);
  mounts[1].transform.rotation.x = q.x(), mounts[1].transform.rotation.y = q.y();
  mounts[1].transform.rotation.z = q.z(), mounts[1].transform.rotation.w = q.w();
  tf.sendTransform(mounts);

  nodelet::Loader loader(false);
  ros::param::set("/situation/inclined_laser/calibration_file", std::string("/dev/null/none"));
  if (!loader.load("/situation", "rugbot_perception/situation", {}, {})) {
    std::fprintf(stderr, "situation_latency: cannot load rugbot_perception/situation\n");
    return 2;
  }
  ros::Publisher front = nh.advertise<sensor_msgs::LaserScan>("scan_front", 10);
  ros::Publisher down = nh.advertise<sensor_msgs::LaserScan>("scan_down", 10);
  ros::Publisher relay_out = nh.advertise<sensor_msgs::LaserScan>("relay", 10);

  Timing timing;
  ros::Subscriber situation_sub = nh.subscribe<rugbot_msgs::Situation>(
      "situation", 10, [&](const rugbot_msgs::Situation::ConstPtr& m) { timing.arrived(m->header.stamp.sec, &timing.situation); });
  ros::Subscriber relay_in = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_front", 10, [&](const sensor_msgs::LaserScan::ConstPtr& m) { relay_out.publish(m); });
  ros::Subscriber relay_back = nh.subscribe<sensor_msgs::LaserScan>(
      "relay", 10, [&](const sensor_msgs::LaserScan::ConstPtr& m) { timing.arrived(m->header.stamp.sec, &timing.relay); });
  ros::WallDuration(0.5).sleep();  // connections

  std::printf("situation_latency: %d scan pairs at 100 Hz through nodelet::Loader (zero-copy)\n", count);
  run(front, down, &timing, 100, 100.0);  // warm-up: first allocations, the tf lookup of the mounts
  run(front, down, &timing, count, 100.0);
  std::vector<double> s, b;
  {
    std::lock_guard<std::mutex> lock(timing.mutex);
    s = timing.situation;
    b = timing.relay;
  }
  const bool ok = rugbot_bench::reportAgainstRelay("situation", s, b, count, 1000.0);
  loader.clear();
  return ok ? 0 : 1;
}
