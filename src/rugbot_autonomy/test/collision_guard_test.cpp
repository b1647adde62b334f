// SPDX-License-Identifier: BSD-3-Clause
// The collision guard on remembered walls: what the laser saw seconds ago still stops a corner.
#include "rugbot_autonomy/collision_guard.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rugbot_autonomy;
using rugbot_perception::LaserScan;

namespace {
constexpr double kDeg = M_PI / 180.0;

/** A 240 deg scan of a wall along y = wall_y (odom), taken by a laser at `laser` (odom). */
LaserScan wallScan(const Pose2D& laser, double wall_y) {
  LaserScan s;
  s.angle_min = static_cast<float>(-120 * kDeg);
  s.angle_increment = static_cast<float>(240 * kDeg / 681);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  for (int i = 0; i < 682; ++i) {
    const double a = laser.yaw + s.angle_min + s.angle_increment * i;
    const double sy = std::sin(a);
    const double d = (sy > 1e-3) ? (wall_y - laser.y) / sy : INFINITY;
    s.ranges.push_back(static_cast<float>(d > 0 && d < 5.6 ? d : INFINITY));
  }
  return s;
}
/** A 240 deg scan that sees nothing. */
LaserScan emptyScan() {
  LaserScan s;
  s.angle_min = static_cast<float>(-120 * kDeg);
  s.angle_increment = static_cast<float>(240 * kDeg / 681);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  s.ranges.assign(682, INFINITY);
  return s;
}

/** The same with a box 0.7 m straight ahead. */
LaserScan boxAheadScan() {
  LaserScan s = emptyScan();
  for (int i = 330; i < 352; ++i) s.ranges[i] = 0.7f;
  return s;
}
}  // namespace

TEST(CollisionGuard, ARearCornerSwingingIntoAWallSeenEarlierIsStopped) {
  CollisionGuard guard;  // body x -0.30..0.56, y +-0.32, 3 cm margin
  // The robot drove along +x with a wall 0.42 m to its left (y = 0.42); the laser saw it ahead.
  for (int k = 0; k < 20; ++k) {
    const Pose2D base{-1.0 + 0.05 * k, 0.0, 0.0};
    guard.addScan(wallScan(Pose2D{base.x + 0.2, 0.0, 0.0}, 0.42), Pose2D{base.x + 0.2, 0.0, 0.0}, 0.1 * k);
  }
  EXPECT_GT(guard.points(), 0u);
  const Pose2D pose{0.0, 0.0, 0.0};
  TrackGeometry g;
  // Straight on is clear; turning right in place swings the rear-left corner into the wall.
  EXPECT_TRUE(guard.safe(g.command(0.3, 0.0), pose));
  const TrackCommand right_turn = g.command(0.0, -1.0);
  EXPECT_FALSE(guard.safe(right_turn, pose));
  bool blocked = true;
  const TrackCommand out = guard.guard(g.command(0.1, -1.0), pose, &blocked);
  EXPECT_FALSE(blocked);
  EXPECT_TRUE(guard.safe(out, pose));
  EXPECT_GT(out.left + out.right, 0.0) << "it keeps going forward";
  // Turning left swings the front-left corner into it instead: 10 cm of room allow neither.
  EXPECT_FALSE(guard.safe(g.command(0.0, 1.0), pose));
  // Still beside the wall 0.5 m on, where the laser no longer sees the part next to the robot.
  EXPECT_FALSE(guard.safe(g.command(0.0, 1.0), Pose2D{0.5, 0.0, 0.0}));
}

TEST(CollisionGuard, ATeammateBehindStopsReversingAndOneAlongsideATurnUntilItLeaves) {
  CollisionGuard guard;  // nothing remembered: only the teammate
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0};
  const TrackCommand back = g.command(-0.25, 0.0), ahead = g.command(0.25, 0.0), turn = g.command(0.0, 1.0);
  EXPECT_TRUE(guard.safe(back, pose));
  // Another Rugbot 0.95 m behind, facing the same way: its front is 0.09 m from this one's back,
  // within 0.6 s of reversing plus its 0.15 m margin.
  guard.setTeammates({Pose2D{-0.95, 0.0, 0.0}});
  EXPECT_FALSE(guard.safe(back, pose)) << "reversed into the teammate";
  EXPECT_TRUE(guard.safe(ahead, pose));
  EXPECT_EQ(guard.points(), 0u) << "a teammate is not memory";
  // Beside it, 0.7 m to the left (0.06 m between the bodies): no turn on the spot, straight on is fine.
  guard.setTeammates({Pose2D{0.0, 0.7, 0.0}});
  EXPECT_FALSE(guard.safe(turn, pose));
  EXPECT_TRUE(guard.safe(ahead, pose));
  bool blocked = false;
  const TrackCommand out = guard.guard(turn, pose, &blocked);
  EXPECT_TRUE(blocked) << "turning on the spot has no safe alternative that keeps turning";
  EXPECT_EQ(out.left + out.right, 0.0);
  // It left: every command is free again.
  guard.setTeammates({});
  EXPECT_TRUE(guard.safe(turn, pose));
  EXPECT_TRUE(guard.safe(back, pose));
}

TEST(CollisionGuard, BoxedInEverythingThatMovesIsBlockedAndOldScansAreForgotten) {
  CollisionGuardParams p;
  p.memory = 10.0;
  CollisionGuard guard(p);
  LaserScan close;  // returns all around at 0.62 m from base_link: nowhere to go
  close.angle_min = static_cast<float>(-M_PI);
  close.angle_increment = static_cast<float>(2 * M_PI / 360);
  close.range_min = 0.02f;
  close.range_max = 5.6f;
  close.ranges.assign(360, 0.62f);
  guard.addScan(close, Pose2D{}, 0.0);
  bool blocked = false;
  const TrackCommand out = guard.guard(TrackCommand{0.3, 0.3, 0.1}, Pose2D{}, &blocked);
  EXPECT_TRUE(blocked);
  EXPECT_EQ(out.left, 0.0);
  EXPECT_DOUBLE_EQ(out.flipper, 0.1);
  // 11 s later (memory 10 s) a new, empty scan replaces it.
  LaserScan open = close;
  open.ranges.assign(360, INFINITY);
  guard.addScan(open, Pose2D{}, 11.0);
  EXPECT_EQ(guard.points(), 0u);
  EXPECT_TRUE(guard.safe(TrackCommand{0.3, 0.3, 0.0}, Pose2D{}));
}

TEST(CollisionGuard, WhereANewScanLooksOlderPointsAreDropped) {
  CollisionGuard guard;
  const LaserScan s = emptyScan(), with_box = boxAheadScan();
  guard.addScan(with_box, Pose2D{}, 0.0);
  TrackGeometry g;
  EXPECT_FALSE(guard.safe(g.command(0.4, 0.0), Pose2D{})) << "the box 0.7 m ahead is in reach";
  // Turned half round, the laser looks away: the box behind is remembered, reversing into it is not safe.
  guard.addScan(s, Pose2D{0.0, 0.0, M_PI}, 0.1);
  EXPECT_FALSE(guard.safe(g.command(-0.8, 0.0), Pose2D{0.0, 0.0, M_PI})) << "reversing into it";
  // Looking there again and seeing nothing: dropped (it moved, or it was a phantom of slip).
  guard.addScan(s, Pose2D{}, 0.2);
  EXPECT_TRUE(guard.safe(g.command(0.4, 0.0), Pose2D{}));
  // A point farther from the new laser than max_range (1.5 m) is not the new scan's to drop: the
  // robot, 1 m behind where it saw the box, looks at it and keeps it.
  guard.addScan(with_box, Pose2D{}, 0.3);
  guard.addScan(s, Pose2D{-1.0, 0.0, 0.0}, 0.4);
  EXPECT_FALSE(guard.safe(g.command(0.4, 0.0), Pose2D{0.0, 0.0, 0.0}));
  guard.forget();
  EXPECT_EQ(guard.points(), 0u);
}

TEST(CollisionGuard, ScrapingPastAWallItMayKeepItsDistanceButNotCloseIt) {
  CollisionGuard guard;  // 3 cm margin; the wall 2 cm off the left side (y = 0.34) is within it
  const Pose2D laser{0.2, 0.0, 0.0};
  guard.addScan(wallScan(laser, 0.34), laser, 0.0);
  TrackGeometry g;
  const Pose2D pose{};
  // Along the wall, either way, keeps the 2 cm: allowed (a margin that forbade it would leave the
  // robot stuck there).
  EXPECT_TRUE(guard.safe(g.command(0.3, 0.0), pose));
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), pose));
  // Turning on the spot swings a left corner into it, either way; so does reversing while turning.
  EXPECT_FALSE(guard.safe(g.command(0.0, 1.0), pose));
  EXPECT_FALSE(guard.safe(g.command(0.0, -1.0), pose));
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.8), pose));
  // Guarding such a turn leaves the straight part.
  bool blocked = true;
  const TrackCommand out = guard.guard(g.command(-0.25, 0.8), pose, &blocked);
  EXPECT_FALSE(blocked);
  EXPECT_NEAR(out.left, out.right, 1e-9);
  EXPECT_LT(out.left, 0.0);
  // 5 cm off, outside the margin, the full margin applies again: drifting 3 cm closer is refused.
  CollisionGuard far;
  far.addScan(wallScan(laser, 0.37), laser, 0.0);
  EXPECT_TRUE(far.safe(g.command(0.3, 0.0), pose));
  EXPECT_FALSE(far.safe(g.command(0.3, 0.3), pose));
}

TEST(CollisionGuard, WhatItSawIsKeptWhileTheRobotStandsAndForgottenAfterItTravels) {
  CollisionGuard guard;  // memory 60 s, memory_distance 3 m
  const LaserScan s = emptyScan(), with_box = boxAheadScan();
  guard.addScan(with_box, Pose2D{}, 0.0);
  // Turned round, it stands 30 s (held, or waiting for the operator): the box behind is kept.
  const Pose2D turned{0.0, 0.0, M_PI};
  for (int k = 1; k <= 300; ++k) guard.addScan(s, turned, 0.1 * k);
  TrackGeometry g;
  EXPECT_FALSE(guard.safe(g.command(-0.8, 0.0), turned)) << "reversing into the box seen 30 s ago";
  // Driving 3 m away (looking away from it all the while) forgets it.
  for (int k = 1; k <= 31; ++k) guard.addScan(s, Pose2D{-0.1 * k, 0.0, M_PI}, 30.0 + 0.1 * k);
  EXPECT_EQ(guard.points(), 0u);
}

TEST(CollisionGuard, APointSeenLongerAgoIsGivenMoreRoomForTheOdometrysDrift) {
  // A box seen 0.7 m ahead; the robot turns round and drives 1 m away from it, looking away, then
  // reverses towards it. With 8 cm a metre of drift the box needs 3 + 8 cm of room, not 3.
  auto run = [](double drift) {
    CollisionGuardParams p;
    p.drift = drift;
    CollisionGuard guard(p);
    guard.addScan(boxAheadScan(), Pose2D{}, 0.0);
    for (int k = 0; k <= 10; ++k) guard.addScan(emptyScan(), Pose2D{-0.1 * k, 0.0, M_PI}, 0.1 * (k + 1));
    // Facing away with the rear (0.30 m behind base_link) 0.21 m from the box: reversing at 0.25 m/s
    // for the 0.6 s horizon leaves 6 cm, outside the 3 cm margin, inside margin and drift.
    return guard.safe(TrackGeometry{}.command(-0.25, 0.0), Pose2D{0.19, 0.0, M_PI});
  };
  EXPECT_TRUE(run(0.0));
  EXPECT_FALSE(run(0.08));
}

TEST(CollisionGuard, TheDriftOfAWallsPointsBehindTheTailDoesNotStopReversingAlongIt) {
  // The robot drove 2.5 m along a wall 6 cm beyond its left side (y = 0.38), the laser 0.2 m ahead
  // of base_link. The wall beside and behind the tail was seen up to 2.5 m of travel ago: up to
  // 20 cm of drift, more than the 6 cm gap. Along the body it may keep that gap, not close it; a
  // point behind the tail, beyond it both along and across, had grown by its larger gap (along)
  // across too, onto the side: reversing the way it came was refused, and with a victim's disc
  // ahead and no room to turn, a mission's robot stood boxed in for minutes.
  CollisionGuard guard;
  TrackGeometry g;
  for (int k = 0; k <= 50; ++k) {
    const Pose2D laser{-2.3 + 0.05 * k, 0.0, 0.0};
    guard.addScan(wallScan(laser, 0.38), laser, 0.1 * k);
  }
  const Pose2D pose{0.0, 0.0, 0.0};
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), pose)) << "straight back along the wall keeps the gap";
  EXPECT_TRUE(guard.safe(g.command(-0.125, 0.0), pose));
  EXPECT_FALSE(guard.safe(g.command(0.0, -0.8), pose)) << "turning right swings the rear-left corner into it";
  EXPECT_FALSE(guard.safe(g.command(-0.25, -0.5), pose)) << "so does reversing with the tail towards it";
  // Skewed 3 degrees with the tail 2 cm nearer the wall, reversing closes 8 mm of a 4.5 cm gap:
  // outside the 3 cm margin still, so it may; the drift does not take the rest of the gap.
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), Pose2D{0.0, 0.0, -3.0 * kDeg}));
}

TEST(CollisionGuard, AfterForgettingOnlyForwardArcsAreSafeUntilTheLaserHasDrivenOnAhead) {
  CollisionGuardParams p;
  p.relearn_distance = 0.3;
  p.relearn_radius = 1.0;
  CollisionGuard guard(p);
  TrackGeometry g;
  Pose2D laser{0.2, 0.0, 0.0};
  guard.addScan(emptyScan(), laser, 0.0);
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), Pose2D{}));
  guard.forget();
  EXPECT_EQ(guard.points(), 0u);
  EXPECT_TRUE(guard.relearning());
  // Nothing remembered, yet the blind side is not vouched for: no reversing, no turn on the spot,
  // no tight arc; straight on and gentle arcs are fine.
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.0), Pose2D{}));
  EXPECT_FALSE(guard.safe(g.command(0.0, 0.5), Pose2D{}));
  EXPECT_FALSE(guard.safe(g.command(0.1, 0.5), Pose2D{}));
  EXPECT_TRUE(guard.safe(g.command(0.25, 0.0), Pose2D{}));
  EXPECT_TRUE(guard.safe(g.command(0.25, 0.2), Pose2D{}));
  bool blocked = false;
  const TrackCommand reverse = guard.guard(g.command(-0.25, 0.0), Pose2D{}, &blocked);
  EXPECT_TRUE(blocked);
  EXPECT_EQ(reverse.left, 0.0);
  // Reversing and turning on the spot do not count.
  for (int k = 1; k <= 10; ++k) guard.addScan(emptyScan(), Pose2D{0.2 - 0.05 * k, 0.0, 0.0}, 0.1 * k);
  guard.addScan(emptyScan(), Pose2D{-0.3, 0.0, 1.5}, 1.1);
  guard.addScan(emptyScan(), Pose2D{-0.3, 0.0, 0.0}, 1.2);
  EXPECT_TRUE(guard.relearning());
  // Driving 0.25 m forward is not enough, 0.35 m is; then the guard trusts its new memory again.
  for (int k = 1; k <= 5; ++k) guard.addScan(emptyScan(), Pose2D{-0.3 + 0.05 * k, 0.0, 0.0}, 1.2 + 0.1 * k);
  EXPECT_TRUE(guard.relearning());
  for (int k = 6; k <= 7; ++k) guard.addScan(emptyScan(), Pose2D{-0.3 + 0.05 * k, 0.0, 0.0}, 1.2 + 0.1 * k);
  EXPECT_FALSE(guard.relearning());
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), Pose2D{-0.15, 0.0, 0.0}));
}

TEST(CollisionGuard, WhileRelearningItOffersAForwardCreepWhereForwardIsClear) {
  CollisionGuard guard;
  TrackCommand c;
  EXPECT_FALSE(guard.relearnCreep(Pose2D{}, &c)) << "not relearning";
  guard.addScan(boxAheadScan(), Pose2D{0.2, 0.0, 0.0}, 0.0);  // a box 0.7 m ahead of the laser
  guard.forget();
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.1);
  ASSERT_TRUE(guard.relearnCreep(Pose2D{}, &c));
  EXPECT_GT(c.left, 0.0);
  EXPECT_DOUBLE_EQ(c.left, c.right);
  // Right up against the box (at x = 0.9; the flippers' tips 1 cm short of it): no creep.
  guard.addScan(boxAheadScan(), Pose2D{0.2, 0.0, 0.0}, 0.2);
  EXPECT_FALSE(guard.relearnCreep(Pose2D{0.33, 0.0, 0.0}, &c));
  EXPECT_EQ(c.left, 0.0);
}

TEST(CollisionGuard, WhileRelearningAWallRightAheadLeavesTheOtherMotionsToTheMapAndTheLaser) {
  // The arena rostest's robot stood for good with a wall's end 7 cm before its flippers: held
  // there, the guard forgot, and relearning let only forward through, which the wall refused.
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.33, 0.0, 0.0};  // the flippers' tips 1 cm short of the box at x = 0.9
  guard.forget();
  guard.addScan(boxAheadScan(), Pose2D{0.2, 0.0, 0.0}, 0.1);
  ASSERT_TRUE(guard.relearning());
  TrackCommand creep;
  ASSERT_FALSE(guard.relearnCreep(pose, &creep)) << "no creep forward";
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), pose)) << "nothing behind in the map or the scan";
  EXPECT_FALSE(guard.safe(g.command(0.0, 0.8), pose)) << "the front swings into the box";
  // A wall the map holds behind still stops the reverse.
  std::vector<rugbot_perception::Point3> wall;
  for (int k = -10; k <= 10; ++k) wall.push_back({-0.1, 0.05 * k, 0.0});
  guard.setMapWalls(wall);
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.0), pose));
  // Where the creep is clear, relearning keeps its rule: the same reverse is refused, wall or not.
  guard.setMapWalls({});
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.2);
  EXPECT_TRUE(guard.relearnCreep(pose, &creep));
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.0), pose));
}

TEST(CollisionGuard, WhileRelearningItMayBackAlongTheWayItCame) {
  CollisionGuard guard;
  TrackGeometry g;
  Trail trail;
  // The robot drove 1 m straight along +x to the origin, then forgot.
  for (int k = 0; k <= 20; ++k) trail.add(Pose2D{-1.0 + 0.05 * k, 0.0, 0.0});
  guard.forget();
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.0), Pose2D{})) << "without the trail: blind";
  EXPECT_TRUE(guard.safe(g.command(-0.25, 0.0), Pose2D{}, &trail)) << "straight back: the body was there";
  EXPECT_FALSE(guard.safe(g.command(0.0, 0.8), Pose2D{}, &trail)) << "turning on the spot swings off it";
  // Facing back the way it came (turned at the end), reversing leaves the trail.
  EXPECT_FALSE(guard.safe(g.command(-0.25, 0.0), Pose2D{0.0, 0.0, M_PI}, &trail));
  bool blocked = true;
  const TrackCommand c = guard.guard(g.command(-0.25, 0.0), Pose2D{}, &blocked, &trail);
  EXPECT_FALSE(blocked);
  EXPECT_LT(c.left, 0.0);
}

TEST(CollisionGuard, RejectsBadRelearnParameters) {
  CollisionGuardParams p;
  p.relearn_radius = 0.0;
  EXPECT_THROW(CollisionGuard{p}, std::invalid_argument);
  p = CollisionGuardParams{};
  p.relearn_distance = -0.1;
  EXPECT_THROW(CollisionGuard{p}, std::invalid_argument);
}

namespace {
/** The SwissRanger's view from a robot at `base` (odom): 0.24 m ahead, 0.27 m up, 0.17 rad down. */
DepthView swissranger(const Pose2D& base) {
  DepthView v;
  v.pose = Pose2D{base.x + 0.24 * std::cos(base.yaw), base.y + 0.24 * std::sin(base.yaw), base.yaw};
  v.z = 0.27;
  v.pitch = 0.17;
  return v;
}
/** A lying victim's side: steep points at x = `x` (odom), y in +-0.25, 0.17..0.25 m up. */
std::vector<rugbot_perception::Point3> victimSide(double x) {
  std::vector<rugbot_perception::Point3> pts;
  for (double y = -0.25; y <= 0.25; y += 0.02)
    for (double z = 0.17; z <= 0.25; z += 0.02) pts.push_back(rugbot_perception::Point3{x, y, z});
  return pts;
}
}  // namespace

TEST(CollisionGuard, AVictimBelowTheLaserSeenByTheDepthCameraStopsTheRobot) {
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0};
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.0);  // the front laser sees over it
  EXPECT_TRUE(guard.safe(g.command(0.4, 0.0), pose));
  guard.addObstacles(victimSide(0.75), swissranger(pose), 0.1);
  EXPECT_GT(guard.points(), 0u);
  EXPECT_FALSE(guard.safe(g.command(0.4, 0.0), pose)) << "0.19 m ahead of the flippers, 0.24 m of travel in 0.6 s";
  EXPECT_TRUE(guard.safe(g.command(-0.3, 0.0), pose)) << "backing away is free";
  // The laser's next scan sees nothing at its height there, and does not erase what lies lower.
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.2);
  EXPECT_FALSE(guard.safe(g.command(0.4, 0.0), pose));
}

TEST(CollisionGuard, ANewerDepthViewDropsOldDepthPointsWhereItLooksAndKeepsThoseItCannotSee) {
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0};
  // 1 m ahead the camera's view is 0.67 m wide: the whole side is in it.
  guard.addObstacles(victimSide(1.0), swissranger(pose), 0.0);
  ASSERT_FALSE(guard.safe(g.command(0.8, 0.0), pose));
  // One frame that misses it (a lying victim's steepness flickers near the camera) keeps it.
  const std::size_t side = guard.points();
  guard.addObstacles({}, swissranger(pose), 0.2);
  EXPECT_EQ(guard.points(), side);
  EXPECT_FALSE(guard.safe(g.command(0.8, 0.0), pose));
  // The victim moved away (or was a phantom): the camera looks there for depth_hold and sees nothing.
  guard.addObstacles({}, swissranger(pose), 1.0);
  EXPECT_EQ(guard.points(), 0u);
  EXPECT_TRUE(guard.safe(g.command(0.8, 0.0), pose));
  // A box beside the robot, seen before it turned away: out of the camera's view now, so kept.
  guard.addObstacles(victimSide(0.75), swissranger(pose), 1.3);
  const std::size_t seen = guard.points();
  guard.addObstacles({}, swissranger(Pose2D{0.0, 0.0, M_PI / 2}), 2.4);
  EXPECT_EQ(guard.points(), seen);
  // Nearer than the camera's minimum range it measures nothing either: also kept.
  DepthView close = swissranger(Pose2D{0.6, 0.0, 0.0});
  EXPECT_FALSE(close.sees(rugbot_perception::Point3{0.75, 0.0, 0.2}, 1.5));
  EXPECT_TRUE(swissranger(pose).sees(rugbot_perception::Point3{0.75, 0.0, 0.2}, 1.5));
  EXPECT_FALSE(swissranger(pose).sees(rugbot_perception::Point3{0.75, 0.0, 1.2}, 1.5)) << "above its view";
}

TEST(CollisionGuard, AFoundVictimBehindStopsReversingIntoItWhereNoSensorLooks) {
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0};
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.0);
  // A victim 0.8 m behind base_link: its disc (0.4 m) is 0.1 m behind the tail (-0.30).
  guard.setVictims({rugbot_perception::Point3{-0.8, 0.0, 0.0}});
  EXPECT_FALSE(guard.safe(g.command(-0.3, 0.0), pose)) << "0.18 m of reversing in 0.6 s";
  EXPECT_TRUE(guard.safe(g.command(0.3, 0.0), pose));
  EXPECT_EQ(guard.points(), 0u) << "victims are not remembered points";
  guard.setVictims({});
  EXPECT_TRUE(guard.safe(g.command(-0.3, 0.0), pose));
  CollisionGuardParams p;
  p.victim_radius = -0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(CollisionGuard, DepthPointsOnAWallTheLaserSeesAreLeftToTheLaser) {
  CollisionGuard guard;
  const Pose2D pose{0.0, 0.0, 0.0};
  // A wall 0.8 m to the left (y = 0.8), which both the laser and the camera see.
  guard.addScan(wallScan(Pose2D{0.2, 0.0, 0.0}, 0.8), Pose2D{0.2, 0.0, 0.0}, 0.0);
  const std::size_t laser_points = guard.points();
  std::vector<rugbot_perception::Point3> wall;
  for (double x = 0.6; x <= 1.2; x += 0.05) wall.push_back(rugbot_perception::Point3{x, 0.8, 0.3});
  DepthView left = swissranger(pose);
  left.pose.yaw = 0.9;  // looking at the wall
  guard.addObstacles(wall, left, 0.1);
  EXPECT_EQ(guard.points(), laser_points) << "the laser keeps the wall fresh; the camera's copy would only drift";
  // A victim 0.3 m short of the same wall is below the laser's plane: its beam passes over it.
  guard.addObstacles({rugbot_perception::Point3{0.9, 0.5, 0.2}}, left, 0.2);
  EXPECT_EQ(guard.points(), laser_points + 1);
}

TEST(CollisionGuard, ACloudStampedJustBeforeTheLatestScanKeepsTheMemoryTimeGoingBackClearsIt) {
  CollisionGuard guard;
  guard.addScan(boxAheadScan(), Pose2D{}, 10.0);
  const std::size_t seen = guard.points();
  ASSERT_GT(seen, 0u);
  guard.addObstacles({}, swissranger(Pose2D{}), 9.95);  // the camera's lag behind the laser
  EXPECT_EQ(guard.points(), seen);
  guard.addScan(emptyScan(), Pose2D{0.0, 0.0, M_PI}, 2.0);  // a bag replayed from its start
  EXPECT_EQ(guard.points(), 0u);
}

TEST(CollisionGuard, AMapWallBesideTheRobotStopsATurnAfterTheMemoryEnded) {
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0};
  const TrackCommand turn = g.command(0.0, -1.0), ahead = g.command(0.3, 0.0);
  // The laser, 0.2 m ahead of base_link, sees nothing; its memory of the wall beside is gone.
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.0);
  EXPECT_TRUE(guard.safe(turn, pose));
  // The map has a wall 0.42 m to the left, along the body, every 5 cm. The scan looks at its part
  // ahead (and drops it); the part beside the tail, behind the laser's 240 degrees, stays.
  std::vector<rugbot_perception::Point3> wall;
  for (double x = -1.0; x <= 1.0; x += 0.05) wall.push_back({x, 0.42, 0.0});
  guard.setMapWalls(wall);
  EXPECT_FALSE(guard.safe(turn, pose)) << "turning right swings the rear-left corner into the map's wall";
  EXPECT_TRUE(guard.safe(ahead, pose)) << "driving along it keeps its distance";
  EXPECT_EQ(guard.points(), 0u) << "map walls are not remembered points";
  EXPECT_FALSE(guard.obstacles().empty()) << "rviz shows them";
  // The memory's forget() is for slip; the map is corrected for it, so its walls stay.
  const std::size_t walls = guard.obstacles().size();
  guard.forget();
  EXPECT_EQ(guard.obstacles().size(), walls);
  guard.setMapWalls({});
  EXPECT_TRUE(guard.safe(ahead, pose));
}

TEST(CollisionGuard, WhereTheLatestScanLooksItHasTheSayOverTheMap) {
  CollisionGuard guard;
  TrackGeometry g;
  // A map wall (the map lags: a door since opened, or cells smeared by SLAM) 0.7 m ahead, which the
  // latest scan looks straight at and does not see: dropped.
  guard.addScan(emptyScan(), Pose2D{0.2, 0.0, 0.0}, 0.0);
  std::vector<rugbot_perception::Point3> ahead_wall, behind_wall;
  for (double y = -0.6; y <= 0.6; y += 0.05) {
    ahead_wall.push_back({0.9, y, 0.0});
    behind_wall.push_back({-0.5, y, 0.0});
  }
  guard.setMapWalls(ahead_wall);
  EXPECT_TRUE(guard.safe(g.command(0.4, 0.0), Pose2D{}));
  // Behind the robot, where the laser cannot look, the map's wall stops reversing.
  guard.setMapWalls(behind_wall);
  EXPECT_FALSE(guard.safe(g.command(-0.4, 0.0), Pose2D{}));
  // Turned round, the next scan looks at it, sees nothing there, and drops it.
  guard.addScan(emptyScan(), Pose2D{-0.2, 0.0, M_PI}, 0.1);
  EXPECT_TRUE(guard.safe(g.command(0.4, 0.0), Pose2D{0.0, 0.0, M_PI}));
}

// Issue 40: a remembered obstacle is forgotten only where a valid beam passes it, never because
// the beams at its bearing became invalid (a dazzled or failing laser returns NaN and error codes).
TEST(CollisionGuard, AnObstacleIsForgottenOnlyWhereAValidBeamPassesIt) {
  CollisionGuard guard;
  TrackGeometry g;
  const Pose2D pose{0.0, 0.0, 0.0}, laser{0.2, 0.0, 0.0};
  LaserScan box = emptyScan();
  for (int i = 330; i < 352; ++i) box.ranges[i] = 0.5f;  // 0.7 m ahead of base_link
  guard.addScan(box, laser, 0.0);
  ASSERT_FALSE(guard.safe(g.command(0.3, 0.0), pose));
  LaserScan invalid = emptyScan();
  for (int i = 300; i < 380; ++i) invalid.ranges[i] = (i % 2) ? NAN : 0.001f;  // NaN and below range_min
  guard.addScan(invalid, laser, 0.1);
  EXPECT_FALSE(guard.safe(g.command(0.3, 0.0), pose)) << "invalid beams say nothing: the box stays";
  LaserScan nearer = emptyScan();
  for (int i = 330; i < 352; ++i) nearer.ranges[i] = 0.3f;  // something in front hides it
  guard.addScan(nearer, laser, 0.2);
  guard.addScan(invalid, laser, 0.3);
  std::size_t behind = 0;
  for (const auto& p : guard.obstacles()) behind += std::abs(p.x - 0.7) < 0.02 ? 1 : 0;
  EXPECT_GT(behind, 0u) << "hidden behind a nearer return, not seen: kept";
  guard.addScan(emptyScan(), laser, 0.4);  // valid beams, nothing within range
  EXPECT_TRUE(guard.safe(g.command(0.3, 0.0), pose)) << "a valid beam passed it: gone";
  EXPECT_EQ(guard.points(), 0u);
}
