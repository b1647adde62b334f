// SPDX-License-Identifier: BSD-3-Clause
// The paper's autonomy thread: every cycle it scores the behaviours on the latest Situation,
// runs the winner and sends its track command; the operator starts and stops it, and teleop
// takes over at once.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <rugbot_msgs/AutonomyState.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/behaviour_selector.h"
#include "rugbot_autonomy/supervisor.h"
#include "rugbot_perception/conversions.h"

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
}  // namespace

class AutonomyNodelet : public nodelet::Nodelet {
 public:
  AutonomyNodelet() : loader_("rugbot_autonomy", "rugbot_autonomy::Behaviour") {}
  ~AutonomyNodelet() override {
    timer_.stop();
    selector_.reset();
    behaviours_.clear();  // before loader_ unloads their libraries
  }

 private:
  void onInit() override;
  void loadBehaviours(const ros::NodeHandle& pnh, const std::string& default_name);
  void situationCb(const rugbot_msgs::Situation::ConstPtr& msg);
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);
  bool startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void cycle(const ros::TimerEvent& e);
  void publishCommand(const TrackCommand& cmd, const ros::Time& stamp);

  // ROS communication
  ros::Subscriber situation_sub_, scan_sub_, teleop_sub_;
  ros::Publisher cmd_pub_, state_pub_;
  ros::ServiceServer start_srv_, stop_srv_;
  ros::Timer timer_;

  // Processing state, guarded by mutex_ (the manager may run callbacks on several threads)
  std::mutex mutex_;
  pluginlib::ClassLoader<Behaviour> loader_;
  std::vector<boost::shared_ptr<Behaviour>> behaviours_;
  std::unique_ptr<BehaviourSelector> selector_;
  std::unique_ptr<Supervisor> supervisor_;
  rugbot_perception::Situation situation_;
  rugbot_perception::LaserScan scan_;
  bool have_scan_ = false;
};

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
  double rate = 10.0, stale_timeout = 0.5;
  std::string default_name = "obstacle_avoidance";
  pnh.param("rate", rate, rate);
  pnh.param("stale_timeout", stale_timeout, stale_timeout);
  pnh.param("default_behaviour", default_name, default_name);
  try {
    if (!(rate > 0.0 && rate <= 100.0)) throw std::invalid_argument("rate must be in (0, 100] Hz");
    supervisor_ = std::make_unique<Supervisor>(stale_timeout);
    loadBehaviours(pnh, default_name);
  } catch (const std::exception& e) {
    NODELET_FATAL("autonomy: bad configuration in %s: %s; autonomy is unavailable",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  cmd_pub_ = nh.advertise<rugbot_msgs::TrackCommand>("track_cmd", 1);
  state_pub_ = nh.advertise<rugbot_msgs::AutonomyState>("autonomy/state", 1, /*latch=*/true);
  situation_sub_ = nh.subscribe("situation", 1, &AutonomyNodelet::situationCb, this);
  scan_sub_ = nh.subscribe("scan_front", 1, &AutonomyNodelet::scanCb, this);
  teleop_sub_ = nh.subscribe("teleop/track_cmd", 1, &AutonomyNodelet::teleopCb, this);
  start_srv_ = nh.advertiseService("autonomy/start", &AutonomyNodelet::startCb, this);
  stop_srv_ = nh.advertiseService("autonomy/stop", &AutonomyNodelet::stopCb, this);
  timer_ = nh.createTimer(ros::Duration(1.0 / rate), &AutonomyNodelet::cycle, this);
  NODELET_INFO("autonomy: %zu behaviours loaded, stopped until autonomy/start", behaviours_.size());
}

void AutonomyNodelet::situationCb(const rugbot_msgs::Situation::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  situation_ = rugbot_perception::fromMsg(*msg);
  supervisor_->sensorData(ros::Time::now().toSec());
}

void AutonomyNodelet::scanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  scan_ = rugbot_perception::fromMsg(*msg);
  have_scan_ = true;
}

void AutonomyNodelet::teleopCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (supervisor_->mode() != Supervisor::Mode::kTeleop) {
      NODELET_INFO("autonomy: teleop took over; autonomy resumes on autonomy/start");
      selector_->reset();
      supervisor_->teleop();
    }
  }
  cmd_pub_.publish(*msg);  // at once, not at the next cycle
}

bool AutonomyNodelet::startCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_->start();
  res.success = true;
  res.message = "autonomy running";
  return true;
}

bool AutonomyNodelet::stopCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    supervisor_->stop();
    selector_->reset();
  }
  publishCommand(TrackCommand{}, ros::Time::now());  // stop now, not at the driver's deadman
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

void AutonomyNodelet::cycle(const ros::TimerEvent& e) {
  rugbot_msgs::AutonomyState state;
  state.header.stamp = e.current_real;
  std::unique_lock<std::mutex> lock(mutex_);
  const Supervisor::Mode mode = supervisor_->update(e.current_real.toSec());
  state.mode = static_cast<uint8_t>(mode);  // Mode's order is AutonomyState's
  for (std::size_t i = 0; i < rugbot_perception::kNumFlags; ++i)
    if (situation_.flags[i].set)
      state.flags_set.push_back(rugbot_perception::flagName(static_cast<rugbot_perception::Flag>(i)));
  if (mode == Supervisor::Mode::kRunning) {
    BehaviourInput in;
    in.situation = &situation_;
    in.front_scan = have_scan_ ? &scan_ : nullptr;
    in.time = e.current_real.toSec();
    const Selection sel = selector_->cycle(in);
    state.behaviour = sel.winner->name();
    lock.unlock();
    publishCommand(sel.command, e.current_real);
  } else {
    lock.unlock();
    if (mode == Supervisor::Mode::kStale) publishCommand(TrackCommand{}, e.current_real);
  }
  state_pub_.publish(state);
}

}  // namespace rugbot_autonomy

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::AutonomyNodelet, nodelet::Nodelet)
