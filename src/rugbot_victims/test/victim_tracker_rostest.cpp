// SPDX-License-Identifier: BSD-3-Clause
// Wiring of the victim tracker nodelet: detections in, numbered victims and markers out,
// the operator's confirm, the line of sight from the detection's frame.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <rugbot_msgs/ConfirmVictim.h>
#include <rugbot_msgs/VictimArray.h>
#include <rugbot_msgs/VictimDetection.h>
#include <visualization_msgs/MarkerArray.h>

TEST(VictimTrackerNodelet, DetectionsBecomeNumberedVictimsTheOperatorConfirms) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<rugbot_msgs::VictimDetection>("victim_detections", 10);
  rugbot_msgs::VictimDetection d;
  d.header.frame_id = "map";
  d.header.stamp = ros::Time(10.0);
  d.source = rugbot_msgs::VictimDetection::THERMAL;
  d.has_position = true;
  d.position.x = 2.0;
  d.position.y = -1.0;
  d.confidence = 0.6f;
  d.temperature = 36.5f;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < end) ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u) << "the tracker never subscribed";
  pub.publish(d);
  d.position.x = 2.1;
  pub.publish(d);

  rugbot_msgs::VictimArray::ConstPtr victims;
  for (int i = 0; i < 50 && !(victims && victims->victims.size() == 1 && victims->victims[0].detections == 2); ++i)
    victims = ros::topic::waitForMessage<rugbot_msgs::VictimArray>("victims", nh, ros::Duration(1.0));
  ASSERT_TRUE(victims);
  ASSERT_EQ(victims->victims.size(), 1u);
  const rugbot_msgs::Victim& v = victims->victims[0];
  EXPECT_EQ(v.id, 1u);
  EXPECT_EQ(v.state, rugbot_msgs::Victim::PENDING);
  EXPECT_NEAR(v.position.x, 2.05, 1e-6);
  EXPECT_NEAR(v.thermal_evidence, 1.0 - 0.4 * 0.4, 1e-5);
  EXPECT_FLOAT_EQ(v.temperature, 36.5f);

  auto markers = ros::topic::waitForMessage<visualization_msgs::MarkerArray>("victims/markers", nh,
                                                                             ros::Duration(5.0));
  ASSERT_TRUE(markers);
  bool label = false;
  for (const auto& m : markers->markers) label |= m.type == m.TEXT_VIEW_FACING && m.text == "1";
  EXPECT_TRUE(label) << "no marker draws the victim's number";

  rugbot_msgs::ConfirmVictim c;
  c.request.id = 1;
  c.request.accept = true;
  ASSERT_TRUE(ros::service::waitForService("victims/confirm", ros::Duration(5.0)));
  ASSERT_TRUE(ros::service::call("victims/confirm", c));
  EXPECT_TRUE(c.response.success);
  victims = ros::topic::waitForMessage<rugbot_msgs::VictimArray>("victims", nh, ros::Duration(5.0));
  ASSERT_TRUE(victims);
  EXPECT_EQ(victims->victims[0].state, rugbot_msgs::Victim::CONFIRMED);
  c.request.id = 7;
  ASSERT_TRUE(ros::service::call("victims/confirm", c));
  EXPECT_FALSE(c.response.success);

  // From a camera at (0, -1) in map (the test's static tf), a blob placed 0.9 m beyond victim 1
  // on the line of sight is victim 1 again; one 0.9 m across that line is a second victim.
  d.header.frame_id = "camera";
  auto publishTwice = [&](double x, double y) {
    d.position.x = x;
    d.position.y = y;
    pub.publish(d);
    pub.publish(d);
  };
  auto waitFor = [&](auto done) {
    victims.reset();
    for (int i = 0; i < 50 && !(victims && done(*victims)); ++i)
      victims = ros::topic::waitForMessage<rugbot_msgs::VictimArray>("victims", nh, ros::Duration(1.0));
    return victims && done(*victims);
  };
  publishTwice(2.9, 0.1);
  ASSERT_TRUE(waitFor([](const rugbot_msgs::VictimArray& a) { return a.victims[0].detections == 4; }));
  EXPECT_EQ(victims->victims.size(), 1u) << "the blob beyond victim 1 made a victim of its own";
  EXPECT_NEAR(victims->victims[0].position.x, 2.05, 1e-6) << "and moved victim 1";
  publishTwice(2.9, 1.5);
  ASSERT_TRUE(waitFor([](const rugbot_msgs::VictimArray& a) { return a.victims.size() == 2; }));
  EXPECT_NEAR(victims->victims[1].position.x, 2.9, 1e-6);
  EXPECT_NEAR(victims->victims[1].position.y, 0.5, 1e-6);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "victim_tracker_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
