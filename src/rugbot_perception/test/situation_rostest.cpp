// SPDX-License-Identifier: BSD-3-Clause
// Wiring of the situation nodelet: a front scan in, a Situation out, with the config's values.
#include <cmath>
#include <mutex>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rugbot_msgs/MotorStatus.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/VictimArray.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>

/** The front laser's scan (682 beams over 240 deg, the config's), every beam at `range` [m]. */
sensor_msgs::LaserScan frontScan(float range) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser_front";
  scan.angle_min = -2.0944f;
  scan.angle_increment = 4.1888f / 681;
  scan.range_min = 0.02f;
  scan.range_max = 5.6f;
  scan.ranges.assign(682, range);
  return scan;
}

TEST(SituationNodelet, FrontObstacleGivesObstacleFlag) {
  ros::NodeHandle nh;
  std::mutex mutex;
  rugbot_msgs::Situation::ConstPtr msg;
  ros::Subscriber sub = nh.subscribe<rugbot_msgs::Situation>("situation", 1, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(mutex);
    msg = m;
  });
  ros::Publisher pub = nh.advertise<sensor_msgs::LaserScan>("scan_front", 1);
  sensor_msgs::LaserScan scan = frontScan(4.0f);
  scan.ranges[341] = 0.40f;  // front ramp: (0.60 - 0.40) / (0.60 - 0.28)
  // Publish until a Situation comes back: the first scans may go out before the connections.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
  for (bool got = false; !got && ros::WallTime::now() < end; ros::WallDuration(0.05).sleep()) {
    pub.publish(scan);
    std::lock_guard<std::mutex> lock(mutex);
    got = static_cast<bool>(msg);
  }
  sub.shutdown();
  ASSERT_TRUE(msg) << "no situation published";
  ASSERT_EQ(msg->flags.size(), rugbot_msgs::SituationFlag::NUM_FLAGS);
  const auto& obstacle = msg->flags[rugbot_msgs::SituationFlag::OBSTACLE];
  EXPECT_TRUE(obstacle.set);
  EXPECT_NEAR(obstacle.directional[rugbot_msgs::SituationFlag::FRONT], 0.625, 1e-5);
  EXPECT_FLOAT_EQ(obstacle.priority, 0.5f);  // from config/rugbot.yaml
  EXPECT_FALSE(msg->flags[rugbot_msgs::SituationFlag::STUCK].set);
  EXPECT_FLOAT_EQ(msg->flags[rugbot_msgs::SituationFlag::DITCH].priority, 0.9f);

  // A 30 deg roll (left side up) and a stalled left track.
  ros::Publisher imu_pub = nh.advertise<sensor_msgs::Imu>("imu/data", 1);
  ros::Publisher motor_pub = nh.advertise<rugbot_msgs::MotorStatus>("motor_status", 1);
  sensor_msgs::Imu imu;
  imu.orientation.x = std::sin(0.5 * 0.5236);
  imu.orientation.w = std::cos(0.5 * 0.5236);
  rugbot_msgs::MotorStatus motors;
  motors.left_stalled = true;
  sub = nh.subscribe<rugbot_msgs::Situation>("situation", 1, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(mutex);
    msg = m;
  });
  bool flagged = false;
  const ros::WallTime end2 = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!flagged && ros::WallTime::now() < end2) {
    imu_pub.publish(imu);
    motor_pub.publish(motors);
    pub.publish(scan);
    ros::WallDuration(0.05).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    flagged = msg->flags[rugbot_msgs::SituationFlag::ROLL_PITCH].set &&
              msg->flags[rugbot_msgs::SituationFlag::MOTORS_STALLING].set;
  }
  sub.shutdown();
  ASSERT_TRUE(flagged) << "no RollPitch and MotorsStalling flags";
  const auto& rp = msg->flags[rugbot_msgs::SituationFlag::ROLL_PITCH];
  EXPECT_NEAR(rp.directional[rugbot_msgs::SituationFlag::RIGHT], (0.5236 - 0.35) / (0.61 - 0.35), 1e-3);
  EXPECT_FLOAT_EQ(msg->flags[rugbot_msgs::SituationFlag::MOTORS_STALLING]
                      .directional[rugbot_msgs::SituationFlag::LEFT], 1.0f);
}

/**
 * Publishes `down` (scan_down) and `front` (scan_front) until a Situation stamped with the front
 * scan's stamp satisfies `ok`; returns the last one with that stamp (null if none came).
 */
template <typename Ok>
rugbot_msgs::Situation::ConstPtr answerWith(const sensor_msgs::LaserScan& front, const sensor_msgs::LaserScan* down, Ok ok) {
  ros::NodeHandle nh;
  std::mutex mutex;
  rugbot_msgs::Situation::ConstPtr answer;
  bool done = false;
  ros::Subscriber sub = nh.subscribe<rugbot_msgs::Situation>("situation", 5, [&](const auto& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (m->header.stamp != front.header.stamp || done) return;
    answer = m;
    done = ok(*m);
  });
  ros::Publisher front_pub = nh.advertise<sensor_msgs::LaserScan>("scan_front", 1);
  ros::Publisher down_pub = nh.advertise<sensor_msgs::LaserScan>("scan_down", 1);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < end) {
    if (down) down_pub.publish(*down);
    ros::WallDuration(0.02).sleep();
    front_pub.publish(front);
    ros::WallDuration(0.03).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    if (done) break;
  }
  sub.shutdown();
  return answer;
}

/** Publishes `scan` until a Situation stamped with its stamp comes back; returns it (null on timeout). */
rugbot_msgs::Situation::ConstPtr answerTo(const sensor_msgs::LaserScan& scan) {
  return answerWith(scan, nullptr, [](const rugbot_msgs::Situation&) { return true; });
}

TEST(SituationNodelet, UnreadableAndMismatchedScansAreBlockedAndTheNodeletGoesOn) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "laser_front";
  scan.angle_min = -2.0944f;
  scan.angle_increment = 4.1888f / 681;
  scan.range_min = 20.0f;  // a driver sending millimetres
  scan.range_max = 5600.0f;
  scan.ranges.assign(682, 4000.0f);
  scan.header.stamp = ros::Time(100, 0);
  auto answer = answerTo(scan);
  ASSERT_TRUE(answer) << "the nodelet stopped answering after a scan in millimetres";
  const auto& obstacle = answer->flags[rugbot_msgs::SituationFlag::OBSTACLE];
  EXPECT_TRUE(obstacle.set);
  for (int d : {rugbot_msgs::SituationFlag::FRONT, rugbot_msgs::SituationFlag::LEFT, rugbot_msgs::SituationFlag::RIGHT})
    EXPECT_FLOAT_EQ(obstacle.directional[d], 1.0f) << "direction " << d << " read as free";

  scan.header.stamp = ros::Time(101, 0);  // no beams at all
  scan.ranges.clear();
  answer = answerTo(scan);
  ASSERT_TRUE(answer);
  EXPECT_FLOAT_EQ(answer->flags[rugbot_msgs::SituationFlag::OBSTACLE].directional[rugbot_msgs::SituationFlag::FRONT], 1.0f);

  // 360 beams where the config says 682: the sectors follow the real count. Beam 180 is the
  // middle of the front sector (135..224) at 0.40 m: (0.60 - 0.40) / 0.32.
  scan.header.stamp = ros::Time(102, 0);
  scan.range_min = 0.02f;
  scan.range_max = 5.6f;
  scan.angle_increment = 4.1888f / 359;
  scan.ranges.assign(360, 4.0f);
  scan.ranges[180] = 0.40f;
  answer = answerTo(scan);
  ASSERT_TRUE(answer);
  EXPECT_NEAR(answer->flags[rugbot_msgs::SituationFlag::OBSTACLE].directional[rugbot_msgs::SituationFlag::FRONT], 0.625, 1e-5);
  EXPECT_FLOAT_EQ(answer->flags[rugbot_msgs::SituationFlag::OBSTACLE].directional[rugbot_msgs::SituationFlag::LEFT], 0.0f);
}

TEST(SituationNodelet, APendingWarmVictimRaisesTheVictimFlags) {
  ros::NodeHandle nh;
  ros::Publisher victims = nh.advertise<rugbot_msgs::VictimArray>("victims", 1, /*latch=*/true);
  rugbot_msgs::VictimArray a;
  rugbot_msgs::Victim v;
  v.id = 1;
  v.state = rugbot_msgs::Victim::PENDING;
  v.thermal_evidence = 0.9f;
  v.first_seen = ros::Time(199, 0);
  v.last_seen = ros::Time(200, 0);
  a.victims.push_back(v);
  victims.publish(a);
  sensor_msgs::LaserScan scan = frontScan(4.0f);
  scan.header.stamp = ros::Time(200, 500000000);
  rugbot_msgs::Situation::ConstPtr answer;
  for (int i = 0; i < 40 && !(answer && answer->flags[rugbot_msgs::SituationFlag::IR_DETECTED_VICTIM].set); ++i) {
    scan.header.stamp += ros::Duration(0.001);
    answer = answerTo(scan);
  }
  ASSERT_TRUE(answer);
  EXPECT_TRUE(answer->flags[rugbot_msgs::SituationFlag::IR_DETECTED_VICTIM].set);
  EXPECT_FALSE(answer->flags[rugbot_msgs::SituationFlag::MOTION_DETECTOR_DETECTED_VICTIM].set);
  EXPECT_TRUE(answer->flags[rugbot_msgs::SituationFlag::DETECTED_VICTIM_WAITING_FOR_USER].set);
}

float obstacleAt(const rugbot_msgs::Situation& s, int direction) {
  return s.flags[rugbot_msgs::SituationFlag::OBSTACLE].directional[direction];
}

// Last: it leaves the nodelet with an inclined laser, which the tests above do not have.
TEST(SituationNodelet, AnInclinedLaserThatGoesSilentCountsAsBlind) {
  using F = rugbot_msgs::SituationFlag;
  sensor_msgs::LaserScan front = frontScan(4.0f);  // nothing near
  // The inclined laser (situation.test's tf: 0.40 m up, 77 deg down): a beam at angle a meets a
  // surface `depth` below the laser at depth / (sin 77 deg cos a). On flat ground (0.40 m
  // below) the beams beyond 60 deg see nothing.
  const auto meets = [](double depth, double a) { return static_cast<float>(depth / (std::sin(1.343903524) * std::cos(a))); };
  sensor_msgs::LaserScan down = front;
  down.header.frame_id = "laser_down";
  for (std::size_t k = 0; k < down.ranges.size(); ++k) {
    const double a = down.angle_min + k * down.angle_increment;
    down.ranges[k] = std::abs(a) < 1.05 ? meets(0.40, a) : 0.0f;
  }
  const auto seesFlatGround = [](const rugbot_msgs::Situation& s) {
    return !s.flags[F::DITCH].set && obstacleAt(s, F::FRONT) < 0.5f && obstacleAt(s, F::LEFT) < 0.5f &&
           obstacleAt(s, F::RIGHT) < 0.5f;
  };
  // First a 10 cm box ahead that only the inclined laser sees (the front laser's beams pass over
  // it): once the Situation shows it, the nodelet has the inclined laser.
  sensor_msgs::LaserScan box = down;
  for (std::size_t k = 0; k < box.ranges.size(); ++k) {
    const double a = box.angle_min + k * box.angle_increment;
    if (std::abs(a) < 0.2) box.ranges[k] = meets(0.30, a);
  }
  box.header.stamp = ros::Time(299, 0);
  front.header.stamp = ros::Time(299, 50000000);
  auto answer = answerWith(front, &box, [](const rugbot_msgs::Situation& s) { return obstacleAt(s, F::FRONT) >= 0.5f; });
  ASSERT_TRUE(answer) << "no Situation to a front scan with the inclined laser on";
  ASSERT_GE(obstacleAt(*answer, F::FRONT), 0.5f) << "the inclined laser's box ahead never showed";
  down.header.stamp = ros::Time(300, 0);
  front.header.stamp = ros::Time(300, 50000000);
  answer = answerWith(front, &down, seesFlatGround);
  ASSERT_TRUE(answer);
  ASSERT_TRUE(seesFlatGround(*answer)) << "flat ground read as a hazard: obstacle front " << obstacleAt(*answer, F::FRONT);

  // A scan behind (0.5 s: beyond max_age 0.3 s, short of silent_after 1 s): not applied, not blind.
  front.header.stamp = ros::Time(300, 500000000);
  answer = answerTo(front);
  ASSERT_TRUE(answer);
  EXPECT_LT(obstacleAt(*answer, F::LEFT), 1.0f) << "blind half a second after the last inclined scan";

  // scan_down stops: a front scan 1.5 s after the last one finds it blind.
  front.header.stamp = ros::Time(301, 500000000);
  answer = answerTo(front);
  ASSERT_TRUE(answer);
  for (int d : {F::FRONT, F::LEFT, F::RIGHT})
    EXPECT_FLOAT_EQ(obstacleAt(*answer, d), 1.0f) << "direction " << d << " read as free without the inclined laser";
  EXPECT_TRUE(answer->flags[F::OBSTACLE].set);

  // It comes back: the ground ahead is free again.
  down.header.stamp = ros::Time(302, 0);
  front.header.stamp = ros::Time(302, 50000000);
  answer = answerWith(front, &down, seesFlatGround);
  ASSERT_TRUE(answer);
  EXPECT_TRUE(seesFlatGround(*answer)) << "still blind after scan_down came back";

  // A front scan that lags the inclined one (its ground filter waited): the inclined laser is
  // alive and its newer scan applies.
  front.header.stamp = ros::Time(301, 800000000);
  answer = answerTo(front);
  ASSERT_TRUE(answer);
  EXPECT_TRUE(seesFlatGround(*answer)) << "blind to a front scan older than the inclined laser's";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "situation_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
