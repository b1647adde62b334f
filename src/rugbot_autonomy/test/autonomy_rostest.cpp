// SPDX-License-Identifier: BSD-3-Clause
// Wiring of the autonomy nodelet: stopped at launch, start, Eq. (2)/(3) from a Situation,
// teleop override, stale data, stop.
#include <algorithm>
#include <cmath>
#include <mutex>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rugbot_msgs/AutonomyState.h>
#include <rugbot_msgs/AutonomyTrace.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <std_srvs/Trigger.h>

namespace {

class AutonomyTest : public ::testing::Test {
 protected:
  AutonomyTest() {
    situation_pub_ = nh_.advertise<rugbot_msgs::Situation>("situation", 1);
    teleop_pub_ = nh_.advertise<rugbot_msgs::TrackCommand>("teleop/track_cmd", 1);
    cmd_vel_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    cmd_sub_ = nh_.subscribe<rugbot_msgs::TrackCommand>("track_cmd", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      cmd_ = *m;
      ++cmds_;
    });
    state_sub_ = nh_.subscribe<rugbot_msgs::AutonomyState>("autonomy/state", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      state_ = *m;
      ++states_;
    });
    trace_sub_ = nh_.subscribe<rugbot_msgs::AutonomyTrace>("autonomy/trace", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      trace_ = *m;
    });
    situation_.flags.resize(rugbot_msgs::SituationFlag::NUM_FLAGS);
    for (std::size_t i = 0; i < situation_.flags.size(); ++i) situation_.flags[i].type = i;
    auto& o = situation_.flags[rugbot_msgs::SituationFlag::OBSTACLE];
    o.set = true;
    o.priority = 0.5;
    o.directional[rugbot_msgs::SituationFlag::FRONT] = 0.4;
    o.directional[rugbot_msgs::SituationFlag::LEFT] = 0.2;
    o.directional[rugbot_msgs::SituationFlag::RIGHT] = 0.6;
  }

  // Waits (wall time) for pred, publishing the situation meanwhile when `feed`.
  template <typename Pred>
  bool waitFor(Pred pred, double timeout, bool feed = true) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      if (feed) situation_pub_.publish(situation_);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pred()) return true;
      }
      ros::WallDuration(0.02).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return pred();
  }

  bool call(const std::string& name) {
    std_srvs::Trigger t;
    return ros::service::waitForService(name, ros::Duration(10.0)) && ros::service::call(name, t) &&
           t.response.success;
  }

  // The spinner thread may be inside a callback: stop them before the members they write go.
  ~AutonomyTest() override { cmd_sub_.shutdown(); state_sub_.shutdown(); trace_sub_.shutdown(); }

  ros::NodeHandle nh_;
  ros::Publisher situation_pub_, teleop_pub_, cmd_vel_pub_;
  ros::Subscriber cmd_sub_, state_sub_, trace_sub_;
  rugbot_msgs::AutonomyTrace trace_;
  std::mutex mutex_;
  rugbot_msgs::Situation situation_;
  rugbot_msgs::TrackCommand cmd_;
  rugbot_msgs::AutonomyState state_;
  int cmds_ = 0, states_ = 0;
};

TEST_F(AutonomyTest, OperatorStartsStopsAndTeleopTakesOver) {
  using State = rugbot_msgs::AutonomyState;
  ASSERT_TRUE(waitFor([&] { return states_ > 3; }, 20.0)) << "no autonomy/state";
  EXPECT_EQ(state_.mode, State::STOPPED);
  EXPECT_EQ(cmds_, 0) << "a stopped autonomy must not drive";

  ASSERT_TRUE(call("autonomy/start"));
  ASSERT_TRUE(waitFor([&] { return state_.mode == State::RUNNING && cmds_ > 2; }, 10.0));
  EXPECT_EQ(state_.behaviour, "obstacle_avoidance");
  EXPECT_NEAR(cmd_.left, 1.75 * 0.6 - 1.25 * 0.6, 1e-6);
  EXPECT_NEAR(cmd_.right, 1.75 * 0.6 - 1.25 * 0.2, 1e-6);
  // The trace explains the cycle: every behaviour's Algorithm III.3 score, the winner, the command.
  ASSERT_TRUE(waitFor([&] { return trace_.winner == "obstacle_avoidance"; }, 5.0));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_EQ(trace_.behaviours.size(), trace_.suitability.size());
    for (std::size_t i = 0; i < trace_.behaviours.size(); ++i)
      if (trace_.behaviours[i] == "obstacle_avoidance") {
        EXPECT_FLOAT_EQ(trace_.suitability[i], 0.5f * 1.0f * 0.5f);
      }
    EXPECT_FLOAT_EQ(trace_.left, static_cast<float>(1.75 * 0.6 - 1.25 * 0.6));
    EXPECT_NE(std::find(trace_.flags_set.begin(), trace_.flags_set.end(), "obstacle"), trace_.flags_set.end());
  }

  // Teleop: its command goes out at once and autonomy yields.
  rugbot_msgs::TrackCommand teleop;
  teleop.left = -0.3;
  teleop.right = 0.3;
  ASSERT_TRUE(waitFor([&] {
    teleop_pub_.publish(teleop);
    return state_.mode == State::TELEOP && cmd_.left == -0.3;
  }, 10.0));
  // For half a second autonomy keeps yielding: every command is the teleop one.
  EXPECT_FALSE(waitFor([&] { return cmd_.left != -0.3 || state_.mode != State::TELEOP; }, 0.5));

  // Back to autonomy, then data goes stale: zero speed.
  ASSERT_TRUE(call("autonomy/start"));
  ASSERT_TRUE(waitFor([&] { return state_.mode == State::RUNNING; }, 10.0));
  ASSERT_TRUE(waitFor([&] { return state_.mode == State::STALE; }, 10.0, /*feed=*/false));
  EXPECT_EQ(cmd_.left, 0.0);
  EXPECT_EQ(cmd_.right, 0.0);

  ASSERT_TRUE(call("autonomy/stop"));
  EXPECT_TRUE(waitFor([&] { return state_.mode == State::STOPPED; }, 10.0));
}

TEST_F(AutonomyTest, AStockTeleopsTwistTakesOverAsTeleop) {
  using State = rugbot_msgs::AutonomyState;
  ASSERT_TRUE(call("autonomy/start"));
  ASSERT_TRUE(waitFor([&] { return state_.mode == State::RUNNING && cmds_ > 2; }, 10.0));
  // teleop_twist_keyboard's Twist: 0.2 m/s ahead turning 0.5 rad/s left, on tracks 0.42 m apart
  // (config/rugbot.yaml): 0.2 -+ 0.5 * 0.21.
  geometry_msgs::Twist twist;
  twist.linear.x = 0.2;
  twist.angular.z = 0.5;
  ASSERT_TRUE(waitFor([&] {
    cmd_vel_pub_.publish(twist);
    return state_.mode == State::TELEOP && std::abs(cmd_.left - (0.2 - 0.5 * 0.21)) < 1e-9;
  }, 10.0)) << "cmd_vel did not take over: mode " << int(state_.mode) << ", left " << cmd_.left;
  EXPECT_NEAR(cmd_.right, 0.2 + 0.5 * 0.21, 1e-9);
  EXPECT_TRUE(std::isnan(cmd_.flipper)) << "a Twist moved the flippers";
  // Autonomy yields to it as to teleop/track_cmd, until autonomy/start.
  EXPECT_FALSE(waitFor([&] { return state_.mode != State::TELEOP; }, 0.5));
  ASSERT_TRUE(call("autonomy/stop"));
  EXPECT_TRUE(waitFor([&] { return state_.mode == State::STOPPED; }, 10.0));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "autonomy_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
