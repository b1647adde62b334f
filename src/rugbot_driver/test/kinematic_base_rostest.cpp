// SPDX-License-Identifier: BSD-3-Clause
// Wiring of the kinematic base nodelet: cmd_vel in, odom, tf and joint states out, deadman.
#include <atomic>
#include <mutex>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_listener.h>

namespace {

class KinematicBaseTest : public ::testing::Test {
 protected:
  KinematicBaseTest() {
    odom_sub_ = nh_.subscribe("odom", 10, &KinematicBaseTest::odomCb, this);
    joint_sub_ = nh_.subscribe("joint_states", 10, &KinematicBaseTest::jointCb, this);
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  }
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    odom_ = *msg;
    ++odom_count_;
  }
  void jointCb(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    joints_ = *msg;
  }
  // Waits on a condition in wall time, publishing `cmd` (if given) while waiting.
  template <typename Pred>
  bool waitFor(Pred pred, double wall_timeout, const geometry_msgs::Twist* cmd = nullptr) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      if (cmd) cmd_pub_.publish(*cmd);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pred()) return true;
      }
      ros::WallDuration(0.02).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return pred();
  }

  // The spinner thread may be inside a callback: stop them before the members they write go.
  ~KinematicBaseTest() override { odom_sub_.shutdown(); joint_sub_.shutdown(); }

  ros::NodeHandle nh_;
  ros::Subscriber odom_sub_, joint_sub_;
  ros::Publisher cmd_pub_;
  std::mutex mutex_;
  nav_msgs::Odometry odom_;
  sensor_msgs::JointState joints_;
  int odom_count_ = 0;
};

TEST_F(KinematicBaseTest, DrivesOnCmdVelAndStopsOnDeadman) {
  ASSERT_TRUE(waitFor([&] { return odom_count_ > 5; }, 20.0)) << "no odom from the base";
  geometry_msgs::Twist forward;
  forward.linear.x = 0.5;
  ASSERT_TRUE(waitFor([&] { return odom_.pose.pose.position.x > 0.5; }, 20.0, &forward))
      << "odom x stayed at " << odom_.pose.pose.position.x;
  EXPECT_NEAR(odom_.twist.twist.linear.x, 0.5, 1e-6);
  EXPECT_EQ(odom_.header.frame_id, "odom");
  EXPECT_EQ(odom_.child_frame_id, "base_link");
  // No more commands: within the 0.5 s deadman plus the deceleration ramp, the base stands.
  EXPECT_TRUE(waitFor([&] { return std::abs(odom_.twist.twist.linear.x) < 1e-9; }, 10.0))
      << "still moving at " << odom_.twist.twist.linear.x;
}

TEST_F(KinematicBaseTest, PublishesTfAndFlipperJoints) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  EXPECT_TRUE(buffer.canTransform("odom", "base_link", ros::Time(0), ros::Duration(10.0)));
  ASSERT_TRUE(waitFor([&] { return joints_.name.size() == 2; }, 10.0));
  EXPECT_EQ(joints_.name[0], "flipper_left_joint");
  EXPECT_EQ(joints_.name[1], "flipper_right_joint");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "kinematic_base_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
