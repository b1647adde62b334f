// SPDX-License-Identifier: BSD-3-Clause
// The paper's behaviours on synthetic inputs: Largest Opening on scans, Back Off's bounds, Victim
// Found's wait, the Motion Planner's yielding and failure reports. A tiny kinematic loop stands in
// for the tracks where a behaviour needs its own motion fed back.
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "rugbot_autonomy/back_off.h"
#include "rugbot_autonomy/collision_guard.h"
#include "rugbot_autonomy/largest_opening.h"
#include "rugbot_autonomy/motion_planner.h"
#include "rugbot_autonomy/victim_found.h"
#include "test_walls.h"

using namespace rugbot_autonomy;
namespace fixtures = rugbot_autonomy::testing;
using rugbot_perception::Direction;
using rugbot_perception::Flag;
using rugbot_perception::LaserScan;
using rugbot_perception::Situation;

namespace {
constexpr double kDeg = M_PI / 180.0;

/** The Rugbot's 682 beams over 240 degrees, range(bearing). */
LaserScan scanOf(const std::function<float(double)>& range) {
  LaserScan s;
  s.angle_min = static_cast<float>(-120.0 * kDeg);
  s.angle_increment = static_cast<float>(240.0 * kDeg / 681.0);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  for (int i = 0; i < 682; ++i) s.ranges.push_back(range(s.angle_min + s.angle_increment * i));
  return s;
}

/** Integrates a track command for dt [s] (differential drive, track width 0.42 m). */
void drive(const TrackCommand& c, double dt, Pose2D* p) {
  const TrackGeometry g;  // 0.42 m
  const double v = g.speed(c), w = g.turnRate(c);
  p->x += v * std::cos(p->yaw) * dt;
  p->y += v * std::sin(p->yaw) * dt;
  p->yaw = normalizeAngle(p->yaw + w * dt);
}

template <class B>
void init(B* b, std::map<std::string, double> params = {}) {
  b->initialize("test", MapParameterSource(std::move(params)));
}
}  // namespace

TEST(LargestOpening, FindsTheWidestGapAmongObstacles) {
  LargestOpeningParams p;  // open beyond 1.2 m, 0.7 m wide
  // Walls at 0.8 m everywhere but a narrow gap at -60 deg (10 deg) and a wide one at +40 deg (40 deg).
  const LaserScan s = scanOf([](double a) {
    if (std::abs(a - 40 * kDeg) < 20 * kDeg) return 3.0f;
    if (std::abs(a + 60 * kDeg) < 5 * kDeg) return 4.0f;
    return 0.8f;
  });
  const Opening o = findLargestOpening(s, p);
  ASSERT_TRUE(o.found);
  EXPECT_NEAR(o.bearing, 40 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(o.width, 2 * 1.2 * std::sin(20 * kDeg), 0.02);
  // The narrow gap alone (0.21 m chord) is too narrow for the robot.
  const LaserScan narrow = scanOf([](double a) { return std::abs(a + 60 * kDeg) < 5 * kDeg ? 4.0f : 0.8f; });
  EXPECT_FALSE(findLargestOpening(narrow, p).found);
}

TEST(LargestOpening, InfinityIsOpenErrorsCloseAndExclusionTrims) {
  LargestOpeningParams p;
  // Nothing in range to the left (REP 117 +Inf); NaN error beams split the right half.
  const LaserScan s = scanOf([](double a) {
    if (a > 30 * kDeg) return INFINITY;
    if (a < -30 * kDeg) return std::abs(a + 60 * kDeg) < 1 * kDeg ? NAN : 5.0f;
    return 0.5f;
  });
  Opening o = findLargestOpening(s, p);
  ASSERT_TRUE(o.found);
  EXPECT_NEAR(o.bearing, 75 * kDeg, 0.5 * kDeg) << "the +Inf half, 90 deg wide";
  // Leave out +-60 deg around the left opening: nothing of it remains, so the right half's larger
  // piece (from -120 to -61 deg, left of it the NaN beams) wins.
  o = findLargestOpening(s, p, 75 * kDeg, 60 * kDeg);
  ASSERT_TRUE(o.found);
  EXPECT_NEAR(o.bearing, -90.5 * kDeg, 0.5 * kDeg);
}

TEST(LargestOpening, TurnsInPlaceUntilFacingTheOpeningThenFinishes) {
  LargestOpening lo;
  init(&lo);
  const LaserScan s = scanOf([](double a) { return std::abs(a + 90 * kDeg) < 25 * kDeg ? 3.0f : 0.9f; });
  Situation sit;
  Pose2D pose{1.0, 2.0, 0.3};
  BehaviourInput in;
  in.situation = &sit;
  in.front_scan = &s;
  in.pose = &pose;
  TrackCommand c;
  Status st = lo.start(in, &c);
  EXPECT_EQ(st, Status::kRunning);
  EXPECT_NEAR(c.left, -c.right, 1e-12) << "in place";
  EXPECT_GT(c.left, 0.0) << "clockwise, to the right";
  int cycles = 0;
  for (; st == Status::kRunning && cycles < 200; ++cycles) {
    drive(c, 0.1, &pose);
    in.time += 0.1;
    st = lo.step(in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_LT(cycles, 40);
  EXPECT_NEAR(normalizeAngle(pose.yaw - (0.3 - 90 * kDeg)), 0.0, 0.1);
  EXPECT_NEAR(pose.x, 1.0, 1e-9);
  EXPECT_TRUE(lo.interruptible());
}

TEST(LargestOpening, DoesNotTurnInPlaceWhenACornerWouldHitSomething) {
  LargestOpening lo;
  init(&lo);
  // The same opening, but a wall 0.45 m to the left, inside the 0.7 m circle the corners sweep.
  const LaserScan s = scanOf([](double a) {
    if (std::abs(a + 90 * kDeg) < 25 * kDeg) return 3.0f;
    return std::abs(a - 90 * kDeg) < 10 * kDeg ? 0.45f : 0.9f;
  });
  Situation sit;
  Pose2D pose;
  BehaviourInput in;
  in.situation = &sit;
  in.front_scan = &s;
  in.pose = &pose;
  TrackCommand c{1, 1, 0};
  EXPECT_EQ(lo.start(in, &c), Status::kDeclined);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);
  // The laser 0.2 m ahead of base_link: a return 0.45 m ahead of the laser is 0.65 m from the centre.
  const LaserScan ahead = scanOf([](double a) { return std::abs(a) < 1 * kDeg ? 0.45f : 3.0f; });
  EXPECT_TRUE(turnInPlaceClear(ahead, Pose2D{}, 0.44));
  EXPECT_FALSE(turnInPlaceClear(ahead, Pose2D{0.2, 0.0, 0.0}, 0.7));
  EXPECT_TRUE(turnInPlaceClear(ahead, Pose2D{0.2, 0.0, 0.0}, 0.6));
}

namespace {
struct BackOffRig {
  BackOff b;
  Situation sit;
  Pose2D pose;
  Trail trail{0.05, 3.0};
  LaserScan scan = scanOf([](double a) { return std::abs(a - 100 * kDeg) < 20 * kDeg ? 4.0f : 0.9f; });
  BehaviourInput in;
  BackOffRig(std::map<std::string, double> params = {}) {
    init(&b, std::move(params));
    sit[Flag::kDitch].set = true;
    sit[Flag::kDitch][Direction::kFront] = 0.9;
    in.situation = &sit;
    in.front_scan = &scan;
    in.pose = &pose;
    in.trail = &trail;
  }
  /** Runs one Back Off; returns the cycles it took. */
  int run(TrackCommand* first = nullptr, int max_cycles = 500) {
    TrackCommand c;
    Status st = b.start(in, &c);
    if (first) *first = c;
    int n = 1;
    for (; st == Status::kRunning && n < max_cycles; ++n) {
      drive(c, 0.1, &pose);
      in.time += 0.1;
      st = b.step(in, &c);
    }
    return n;
  }
};
}  // namespace

TEST(BackOff, ReversesItsDistanceAlongTheTrailThenTurnsToTheOpening) {
  BackOffRig r;
  // The robot came along a quarter circle of radius 1 m, ending at (1, 1) heading +x... then
  // along +x: reversing must follow the straight part back, not swing out.
  for (int k = 0; k <= 40; ++k) r.trail.add(Pose2D{-1.0 + 0.05 * k, 1.0, 0.0});
  r.pose = Pose2D{1.0, 1.0, 0.0};
  TrackCommand first;
  double min_x = 1e9, max_dev = 0.0;
  TrackCommand c;
  Status st = r.b.start(r.in, &first);
  c = first;
  EXPECT_LT(first.left, 0.0);
  EXPECT_LT(first.right, 0.0);
  int n = 0;
  while (st == Status::kRunning && n++ < 300) {
    if (r.b.phase() == BackOff::Phase::kReversing) {
      min_x = std::min(min_x, r.pose.x);
      max_dev = std::max(max_dev, std::abs(r.pose.y - 1.0));
    }
    drive(c, 0.1, &r.pose);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_NEAR(min_x, 0.6, 0.05) << "backed 0.4 m";
  EXPECT_LT(max_dev, 0.02) << "along the trail";
  // Then Largest Opening turned to the only opening, at +100 deg.
  EXPECT_NEAR(normalizeAngle(r.pose.yaw - 100 * kDeg), 0.0, 0.12);
  EXPECT_TRUE(r.b.helpRequest().empty());
}

TEST(BackOff, ReversingRetracesTheTrailsPosesHeadingIncluded) {
  // The robot came along a left-hand arc of radius 1 m, heading along it: backing out, the body
  // must take the poses it had (position and heading), not cut the arc as pursuit would.
  BackOffRig r;
  const double radius = 1.0;
  for (int k = 0; k <= 30; ++k) {
    const double a = 0.05 * k / radius;  // 5 cm along the arc
    r.trail.add(Pose2D{radius * std::sin(a), radius * (1.0 - std::cos(a)), a});
  }
  r.pose = r.trail.points().back();
  const Pose2D end = r.pose;
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double worst_offset = 0.0, worst_heading = 0.0;
  for (int n = 0; st == Status::kRunning && r.b.phase() == BackOff::Phase::kReversing && n < 100; ++n) {
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    // Off the arc, and off its heading there.
    const double along = std::atan2(r.pose.x, radius - r.pose.y);
    worst_offset = std::max(worst_offset, std::abs(std::hypot(r.pose.x, radius - r.pose.y) - radius));
    worst_heading = std::max(worst_heading, std::abs(normalizeAngle(along - r.pose.yaw)));
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_LT(worst_offset, 0.03);
  EXPECT_LT(worst_heading, 0.08);
  EXPECT_NEAR(std::hypot(r.pose.x - end.x, r.pose.y - end.y), 0.4, 0.06) << "its distance";
}

TEST(BackOff, ReversingRetracesATurnOnTheSpotInsteadOfCuttingTheCorner) {
  // The way in: along +x to the origin, a quarter turn on the spot to the left, 0.3 m along +y.
  BackOffRig r;
  for (int k = -12; k <= 0; ++k) r.trail.add(Pose2D{0.05 * k, 0.0, 0.0});
  for (int k = 1; k <= 6; ++k) r.trail.add(Pose2D{0.0, 0.05 * k, M_PI / 2});
  r.pose = Pose2D{0.0, 0.3, M_PI / 2};
  auto segment = [](double px, double py, double ax, double ay, double bx, double by) {
    const double t = std::clamp(((px - ax) * (bx - ax) + (py - ay) * (by - ay)) / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay)), 0.0, 1.0);
    return std::hypot(px - ax - t * (bx - ax), py - ay - t * (by - ay));
  };
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double worst = 0.0;
  for (int n = 0; st == Status::kRunning && r.b.phase() == BackOff::Phase::kReversing && n < 100; ++n) {
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    worst = std::max(worst, std::min(segment(r.pose.x, r.pose.y, -0.6, 0.0, 0.0, 0.0),
                                     segment(r.pose.x, r.pose.y, 0.0, 0.0, 0.0, 0.3)));
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_LT(worst, 0.04) << "it cut the corner";
  EXPECT_NEAR(normalizeAngle(r.pose.yaw), 0.0, 0.15) << "it turned back on the spot";
  EXPECT_LT(r.pose.x, 0.0);
}

TEST(BackOff, ReversingIsBoundedInTimeWhenTheRobotDoesNotMove) {
  BackOffRig r({{"max_time", 2.0}, {"opening/timeout", 1.0}});
  for (int k = -20; k <= 0; ++k) r.trail.add(Pose2D{0.05 * k, 0.0, 0.0});
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  EXPECT_EQ(r.b.phase(), BackOff::Phase::kReversing);
  int cycles = 1;
  while (st == Status::kRunning && cycles < 1000) {  // a wedged robot: the pose never changes
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
    ++cycles;
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_LE(cycles, 32) << "2 s reversing + 1 s turning, at 10 Hz";
}

TEST(BackOff, NeverReversesBeyondTheTrailsStart) {
  // The robot had come only 0.25 m when it got stuck: behind the trail's start is ground the
  // front-looking lasers never saw (in the arena, a wall 0.1 m further back).
  BackOffRig r;
  for (int k = -5; k <= 0; ++k) r.trail.add(Pose2D{0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{0.0, 0.0, 0.0};
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double min_x = 0.0;
  for (int n = 0; st == Status::kRunning && n < 300; ++n) {
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    min_x = std::min(min_x, r.pose.x);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_GT(min_x, -0.25 - 0.03) << "it backed past the trail's start";
  EXPECT_LT(min_x, -0.15) << "it backed along the trail it had";

  // No trail at all: it turns on the spot, and never drives backwards.
  BackOffRig bare;
  st = bare.b.start(bare.in, &c);
  for (int n = 0; st == Status::kRunning && n < 300; ++n) {
    EXPECT_NE(bare.b.phase(), BackOff::Phase::kReversing);
    EXPECT_GE(c.left + c.right, -1e-9) << "a net reverse command with no trail behind";
    drive(c, 0.1, &bare.pose);
    bare.in.time += 0.1;
    st = bare.b.step(bare.in, &c);
  }
  EXPECT_NEAR(normalizeAngle(bare.pose.yaw - 100 * kDeg), 0.0, 0.12) << "it turned to the opening";
}

TEST(BackOff, ComeHereBackingItTurnsInsteadOfBackingOnIntoGroundNoLaserSaw) {
  // The yellow arena's start corner (a mission rostest's run 14, its odometry replayed through
  // Trail): forward 0.16 m, backing on a right-hand arc, forward, backing again. The trail that is
  // left lies ahead of the robot; backing "along" it had gone straight on back, 0.15 m beyond
  // every pose the body had had, into the west wall the lasers had never seen.
  BackOffRig r;
  for (const Pose2D& p : {Pose2D{0.000, 0.000, 0.000}, Pose2D{0.053, 0.000, 0.007}, Pose2D{0.107, 0.001, 0.020},
                          Pose2D{0.161, 0.002, 0.033}, Pose2D{0.131, 0.047, -0.439}, Pose2D{0.175, 0.073, -0.261},
                          Pose2D{0.131, 0.105, -0.554}, Pose2D{0.086, 0.137, -0.708}, Pose2D{0.049, 0.175, -0.851}})
    r.trail.add(p);
  ASSERT_GT(r.trail.length(), 0.4) << "trail enough for a whole backing";
  r.pose = Pose2D{0.043, 0.181, -0.765};
  const Pose2D start = r.pose;
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double worst_back = 0.0;  // [m] the farthest behind its start pose the body went
  for (int n = 0; st == Status::kRunning && n < 300; ++n) {
    EXPECT_NE(r.b.phase(), BackOff::Phase::kReversing);
    double ahead, side;
    toLocal(start, r.pose.x, r.pose.y, &ahead, &side);
    worst_back = std::max(worst_back, -ahead);
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_LT(worst_back, 0.02) << "it backed on, off the trail's end";
  EXPECT_NEAR(normalizeAngle(r.pose.yaw - start.yaw - 100 * kDeg), 0.0, 0.12) << "it turned to the opening";
}

TEST(BackOff, AsksForHelpAfterRepeatedTriesAndCanBeHaltedAnyCycle) {
  BackOffRig r({{"retries", 2}, {"retry_window", 60.0}});
  for (int i = 0; i < 3; ++i) {
    TrackCommand c;
    r.b.start(r.in, &c);
    EXPECT_TRUE(r.b.sequenceUnfinished());
    r.b.halt();  // cancelled at its first cycle
    EXPECT_FALSE(r.b.sequenceUnfinished());
    EXPECT_TRUE(r.b.helpRequest().empty()) << "try " << i;
    r.in.time += 5.0;
  }
  TrackCommand c{1, 1, 0};
  EXPECT_EQ(r.b.start(r.in, &c), Status::kFinished);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);
  EXPECT_NE(r.b.helpRequest().find("needs the operator"), std::string::npos);
  // Outside the window the count starts over.
  r.in.time += 100.0;
  r.b.start(r.in, &c);
  EXPECT_TRUE(r.b.helpRequest().empty());
}

TEST(BackOff, StartsWithNothingToDoAreTriedEveryCycleAndAskTheOperatorOnceAWindow) {
  // Come backing between walls (no trail behind), the only opening where the trouble is: every
  // start ends in its first cycle and Stuck brings it back the next. Four missions' robots asked
  // the operator every 2.5 s so, up to 36 times, counted as five starts within the window.
  BackOffRig r;  // retries 3, retry_window 30 s
  r.scan = scanOf([](double a) { return std::abs(a) < 0.3 ? 4.0f : 0.3f; });
  std::vector<double> asked;
  for (int n = 0; n <= 130; ++n, r.in.time += 0.5) {  // 65 s, a start every cycle
    TrackCommand c{1, 1, 0};
    const Status st = r.b.start(r.in, &c);
    EXPECT_NE(st, Status::kRunning) << "nothing to do at " << r.in.time << " s";
    EXPECT_EQ(c.left, 0.0);
    EXPECT_EQ(c.right, 0.0);
    if (!r.b.helpRequest().empty()) {
      EXPECT_NE(r.b.helpRequest().find("neither a way back nor a turn"), std::string::npos) << r.b.helpRequest();
      asked.push_back(r.in.time);
    }
  }
  ASSERT_EQ(asked.size(), 2u) << "once a window, not every fifth start";
  EXPECT_DOUBLE_EQ(asked[0], 30.0);
  EXPECT_DOUBLE_EQ(asked[1], 60.5) << "the operator's restart begins afresh";
  // A start that runs in between ends the streak, and so do tries further apart than the window
  // divided among 1 + retries starts (7.5 s).
  BackOffRig q;
  q.scan = r.scan;
  for (int n = 0; n < 8; ++n, q.in.time += 8.0) {
    TrackCommand c;
    q.b.start(q.in, &c);
    EXPECT_TRUE(q.b.helpRequest().empty()) << "at " << q.in.time << " s";
  }
  for (int n = 0; n < 80; ++n, q.in.time += 0.5) {  // 40 s, a start every cycle
    TrackCommand c;
    const bool opening = n == 30;  // at 15 s, the walls around gone for a cycle: a turn to run
    q.scan = scanOf([&](double a) { return opening || std::abs(a) < 0.3 ? 4.0f : 0.3f; });
    EXPECT_EQ(q.b.start(q.in, &c) == Status::kRunning, opening) << "at " << q.in.time << " s";
    EXPECT_TRUE(q.b.helpRequest().empty()) << "at " << q.in.time << " s";
    q.b.halt();
  }
}

TEST(BackOff, HandlesItsFourFlagsAndRejectsBadParameters) {
  BackOff b;
  init(&b);
  for (Flag f : {Flag::kStuck, Flag::kDitch, Flag::kRollPitch, Flag::kMotorsStalling}) EXPECT_TRUE(b.handles(f));
  EXPECT_FALSE(b.handles(Flag::kObstacle));
  EXPECT_THROW(init(&b, {{"distance", -1.0}}), std::invalid_argument);
  EXPECT_THROW(init(&b, {{"opening/turn_rate", 0.0}}), std::invalid_argument);
}

TEST(VictimFound, StopsUntilTheFlagsClearOrTheTimeout) {
  VictimFound v;
  init(&v, {{"timeout", 30.0}});
  EXPECT_FALSE(v.interruptible());
  EXPECT_DOUBLE_EQ(v.priority(), 1.0);
  Situation s;
  s[Flag::kIrDetectedVictim].set = true;
  s[Flag::kDetectedVictimWaitingForUser].set = true;
  BehaviourInput in;
  in.situation = &s;
  TrackCommand c{0.5, 0.5, 0.0};
  EXPECT_EQ(v.start(in, &c), Status::kRunning);
  EXPECT_EQ(c.left, 0.0);
  in.time = 10.0;
  s[Flag::kIrDetectedVictim].set = false;  // out of sight, still waiting
  EXPECT_EQ(v.step(in, &c), Status::kRunning);
  s[Flag::kDetectedVictimWaitingForUser].set = false;  // the operator answered
  EXPECT_EQ(v.step(in, &c), Status::kDeclined);
  s[Flag::kDetectedVictimWaitingForUser].set = true;
  EXPECT_EQ(v.start(in, &c), Status::kRunning);
  in.time = 40.1;
  EXPECT_EQ(v.step(in, &c), Status::kDeclined) << "30 s without an answer";
}

namespace {
struct Failures : PlanFeedback {
  std::vector<Pose2D> goals, viewed;
  void goalFailed(const Pose2D& g) override { goals.push_back(g); }
  void goalViewed(const Pose2D& g) override { viewed.push_back(g); }
};
}  // namespace

TEST(MotionPlanner, TurnsOntoThePathFollowsItAndYieldsToCriticalFlags) {
  MotionPlanner mp;
  init(&mp, {{"follow_distance", 1.0}});
  Situation s;
  s[Flag::kPlannerTimer].set = true;
  Plan plan;
  plan.valid = true;
  for (int k = 0; k <= 60; ++k) plan.path.push_back(Pose2D{0.0, 0.05 * k, 0.0});  // straight up +y
  plan.goal = plan.path.back();
  Pose2D pose{0.0, 0.0, 0.0};  // facing +x: a quarter turn left first
  BehaviourInput in;
  in.situation = &s;
  in.pose = &pose;
  in.plan = &plan;
  TrackCommand c;
  Status st = mp.start(in, &c);
  EXPECT_EQ(mp.phase(), MotionPlanner::Phase::kTurning);
  EXPECT_LT(c.left, 0.0);
  EXPECT_GT(c.right, 0.0);
  int n = 0;
  while (st == Status::kRunning && n++ < 200) {
    drive(c, 0.1, &pose);
    in.time += 0.1;
    st = mp.step(in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_NEAR(pose.y, 1.0, 0.1) << "followed for follow_distance";
  EXPECT_LT(std::abs(pose.x), 0.1);

  // A ditch ends the run at once.
  pose = Pose2D{0.0, 0.0, M_PI / 2};
  in.time = 0.0;
  ASSERT_EQ(mp.start(in, &c), Status::kRunning);
  s[Flag::kDitch].set = true;
  EXPECT_EQ(mp.step(in, &c), Status::kDeclined);
  EXPECT_EQ(c.left, 0.0);
  // And a plan older than max_plan_age is not used.
  s[Flag::kDitch].set = false;
  in.time = 10.0;
  EXPECT_EQ(mp.start(in, &c), Status::kDeclined);
}

namespace {
/** @brief A Motion Planner's world: a 2 m straight plan, the robot at its start, failures recorded. */
struct PlannerRig {
  PlannerRig() {
    plan.valid = true;
    plan.path = {Pose2D{0, 0, 0}, Pose2D{1, 0, 0}, Pose2D{2, 0, 0}};
    plan.goal = plan.path.back();
    in.situation = &s;
    in.pose = &pose;
    in.plan = &plan;
    in.planner = &failures;
  }
  Situation s;
  Plan plan;
  Pose2D pose;
  Failures failures;
  BehaviourInput in;
};
}  // namespace

TEST(MotionPlanner, AtAViewGoalItTurnsToFaceWhatItLooksInto) {
  // A 1 m plan up +y to a place to look west from, into a pocket too narrow to enter.
  MotionPlanner mp;
  init(&mp, {{"follow_distance", 3.0}});
  PlannerRig rig;
  rig.plan.path.clear();
  for (int k = 0; k <= 20; ++k) rig.plan.path.push_back(Pose2D{0.0, 0.05 * k, 0.0});
  rig.plan.goal = rig.plan.path.back();
  rig.plan.face = M_PI;
  rig.pose.yaw = M_PI / 2;
  TrackCommand c;
  Status st = mp.start(rig.in, &c);
  bool faced = false;
  for (int n = 0; st == Status::kRunning && n < 200; ++n) {
    drive(c, 0.1, &rig.pose);
    rig.in.time += 0.1;
    st = mp.step(rig.in, &c);
    faced = faced || mp.phase() == MotionPlanner::Phase::kFacing;
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_TRUE(faced);
  EXPECT_NEAR(rig.pose.y, 1.0, 0.3) << "at the goal";
  EXPECT_NEAR(std::abs(normalizeAngle(rig.pose.yaw)), M_PI, 0.26) << "facing west";
  EXPECT_TRUE(rig.failures.goals.empty());
  // The planner is told it has looked from there, once.
  ASSERT_EQ(rig.failures.viewed.size(), 1u);
  EXPECT_DOUBLE_EQ(rig.failures.viewed[0].y, rig.plan.goal.y);

  // Without a heading to face, the run ends at the goal as it faced on the way.
  rig.plan.face.reset();
  rig.pose = Pose2D{0.0, 0.0, M_PI / 2};
  rig.in.time = 0.0;
  st = mp.start(rig.in, &c);
  for (int n = 0; st == Status::kRunning && n < 200; ++n) {
    drive(c, 0.1, &rig.pose);
    rig.in.time += 0.1;
    st = mp.step(rig.in, &c);
  }
  EXPECT_NEAR(rig.pose.yaw, M_PI / 2, 0.2);
  EXPECT_EQ(rig.failures.viewed.size(), 1u) << "a frontier goal is no look into a pocket";

  // A view goal where the robot stands (a path of one cell): it turns to face, and says so.
  rig.plan.path = {Pose2D{0.0, 0.0, 0.0}};
  rig.plan.goal = rig.plan.path.back();
  rig.plan.face = 0.0;
  rig.pose = Pose2D{0.0, 0.0, M_PI / 2};
  rig.in.time = 0.0;
  rig.plan.stamp = 0.0;
  st = mp.start(rig.in, &c);
  EXPECT_EQ(mp.phase(), MotionPlanner::Phase::kFacing);
  for (int n = 0; st == Status::kRunning && n < 200; ++n) {
    drive(c, 0.1, &rig.pose);
    rig.in.time += 0.1;
    st = mp.step(rig.in, &c);
  }
  EXPECT_NEAR(normalizeAngle(rig.pose.yaw), 0.0, 0.26) << "facing east";
  EXPECT_LT(std::hypot(rig.pose.x, rig.pose.y), 0.05) << "turned in place";
  EXPECT_EQ(rig.failures.viewed.size(), 2u);
  // Without a heading to face, a path of one cell is nothing to go by.
  rig.plan.face.reset();
  EXPECT_EQ(mp.start(rig.in, &c), Status::kDeclined);
}

TEST(MotionPlanner, AWallInFrontDoesNotCutTheTurnOntoThePathShort) {
  // The plan leads up +y, the robot faces +x and a wall close ahead. Yielding mid-turn would leave
  // Obstacle Avoidance facing half-way, to drive on that way; the turn in place ends first, then
  // following yields to the wall, which is now at the side.
  MotionPlanner mp;
  init(&mp, {{"yield_severity", 0.6}, {"yield_while_turning", 0.0}});
  PlannerRig rig;
  rig.plan.path.clear();
  for (int k = 0; k <= 40; ++k) rig.plan.path.push_back(Pose2D{0.0, 0.05 * k, 0.0});
  rig.plan.goal = rig.plan.path.back();
  auto& obstacle = rig.s[Flag::kObstacle];
  obstacle.set = true;
  obstacle[Direction::kFront] = 0.8;
  TrackCommand c;
  Status st = mp.start(rig.in, &c);
  EXPECT_EQ(mp.phase(), MotionPlanner::Phase::kTurning);
  for (int n = 0; st == Status::kRunning && n < 100; ++n) {
    drive(c, 0.1, &rig.pose);
    rig.in.time += 0.1;
    if (std::abs(normalizeAngle(rig.pose.yaw)) > 0.8) {  // the wall now on the right
      obstacle[Direction::kFront] = 0.2;
      obstacle[Direction::kRight] = 0.8;
    }
    st = mp.step(rig.in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_NEAR(rig.pose.yaw, M_PI / 2, 0.3) << "turned onto the path before yielding";
  EXPECT_LT(std::hypot(rig.pose.x, rig.pose.y), 0.05) << "yielded before driving on";
}

TEST(MotionPlanner, WhereNoTurnFitsItBacksAlongAPathThatLeadsBehind) {
  // A dead end 1.3 m wide from x = 0 to 2.2 m: no turn in place fits inside (0.7 m sweep), and its
  // end is closer than dead_end_range (1.5 m). The
  // robot faces its end; the plan leads back out and on to x = -2. It backs out, turns, follows
  // (the run's follow_distance counts the backing too).
  bool end_wall = true;  // false: a corridor as narrow, open ahead
  auto scanAt = [&end_wall](const Pose2D& p) {
    return scanOf([&end_wall, p](double a) {
      if (p.x < 0.0) return 5.0f;
      const double s = std::abs(std::sin(a)), c = std::cos(a);
      double r = s > 0.05 ? 0.65 / s : 5.0;
      if (end_wall && c > 0.05) r = std::min(r, (2.2 - p.x) / c);
      return static_cast<float>(std::min(5.0, r));
    });
  };
  auto run = [&](double reverse_distance, double* min_x, double* last_yaw, const Trail* trail = nullptr) {
    MotionPlanner mp;
    init(&mp, {{"reverse_distance", reverse_distance}, {"follow_distance", 3.0}, {"timeout", 60.0}});
    PlannerRig rig;
    rig.in.trail = trail;
    rig.pose = Pose2D{1.5, 0.0, 0.0};
    rig.plan.path.clear();
    for (int k = 0; k <= 70; ++k) rig.plan.path.push_back(Pose2D{1.5 - 0.05 * k, 0.0, M_PI});
    rig.plan.goal = rig.plan.path.back();
    LaserScan scan = scanAt(rig.pose);
    rig.in.front_scan = &scan;
    TrackCommand c;
    Status st = mp.start(rig.in, &c);
    *min_x = rig.pose.x;
    int n = 0;
    for (; st == Status::kRunning && n < 600; ++n) {
      if (rig.pose.x > 0.0) {
        EXPECT_FALSE(std::abs(c.left + c.right) < 1e-9 && std::abs(c.left - c.right) > 1e-9)
            << "a turn in place inside the dead end, at x = " << rig.pose.x;
      }
      drive(c, 0.1, &rig.pose);
      *min_x = std::min(*min_x, rig.pose.x);
      scan = scanAt(rig.pose);
      rig.in.time += 0.1;
      st = mp.step(rig.in, &c);
    }
    *last_yaw = rig.pose.yaw;
    return n;
  };
  double min_x = 0.0, yaw = 0.0;
  EXPECT_EQ(run(0.0, &min_x, &yaw), 0) << "off: it yields at once, as before";
  EXPECT_DOUBLE_EQ(min_x, 1.5);
  run(2.5, &min_x, &yaw);
  EXPECT_LT(min_x, -1.0) << "backed out, turned and followed the path on";
  EXPECT_LT(std::abs(normalizeAngle(yaw - M_PI)), 0.3) << "facing along the path";
  run(1.0, &min_x, &yaw);
  EXPECT_NEAR(min_x, 0.5, 0.1) << "no further back than reverse_distance";
  // It came 0.6 m into the dead end: it backs no farther than that. Having come nowhere (the
  // start), it does not back at all: nothing has seen behind it.
  Trail trail;
  for (int k = 0; k <= 12; ++k) trail.add(Pose2D{0.9 + 0.05 * k, 0.0, 0.0});
  run(2.5, &min_x, &yaw, &trail);
  EXPECT_NEAR(min_x, 0.9, 0.1) << "no further back than the trail";
  Trail none;
  EXPECT_EQ(run(2.5, &min_x, &yaw, &none), 0) << "no trail: it yields at once";
  end_wall = false;
  EXPECT_EQ(run(2.5, &min_x, &yaw), 0) << "with room ahead it yields: Obstacle Avoidance drives on";
  MotionPlanner bad;
  EXPECT_THROW(init(&bad, {{"reverse_distance", -1.0}}), std::invalid_argument);
  EXPECT_THROW(init(&bad, {{"reverse_speed", 0.0}}), std::invalid_argument);
}

TEST(MotionPlanner, AGoalWithoutProgressIsReportedAfterRepeatedRuns) {
  MotionPlanner mp;
  init(&mp, {{"max_failures", 2}, {"timeout", 1.0}, {"min_run_time", 0.5}});
  PlannerRig rig;
  Plan& plan = rig.plan;
  Failures& failures = rig.failures;
  BehaviourInput& in = rig.in;
  for (int run = 0; run < 2; ++run) {
    plan.stamp = in.time;
    TrackCommand c;
    Status st = mp.start(in, &c);
    while (st == Status::kRunning) {  // blocked: the robot never moves
      in.time += 0.1;
      st = mp.step(in, &c);
    }
    EXPECT_EQ(failures.goals.size(), static_cast<std::size_t>(run)) << "run " << run;
  }
  ASSERT_EQ(failures.goals.size(), 1u);
  EXPECT_DOUBLE_EQ(failures.goals[0].x, 2.0);
}

TEST(MotionPlanner, RunsCutShortByAYieldAreNotCountedAsFailures) {
  MotionPlanner mp;
  init(&mp, {{"max_failures", 1}, {"min_run_time", 2.0}, {"yield_severity", 0.6}});
  PlannerRig rig;
  Situation& s = rig.s;
  Plan& plan = rig.plan;
  Failures& failures = rig.failures;
  BehaviourInput& in = rig.in;
  // A wall close beside: every run yields in its first cycles. Ten of them fail nothing.
  for (int run = 0; run < 10; ++run) {
    plan.stamp = in.time;
    TrackCommand c;
    s[Flag::kObstacle].set = false;
    Status st = mp.start(in, &c);
    in.time += 0.1;
    s[Flag::kObstacle].set = true;
    s[Flag::kObstacle].directional[static_cast<int>(Direction::kLeft)] = 0.9;
    while (st == Status::kRunning) st = mp.step(in, &c), in.time += 0.1;
    EXPECT_TRUE(failures.goals.empty()) << "run " << run;
  }
  // A run that had its chance (3 s standing, no progress) does.
  s[Flag::kObstacle].set = false;
  plan.stamp = in.time;
  TrackCommand c;
  Status st = mp.start(in, &c);
  for (int k = 0; k < 30 && st == Status::kRunning; ++k) in.time += 0.1, st = mp.step(in, &c);
  s[Flag::kStuck].set = true;
  in.time += 0.1;
  mp.step(in, &c);
  EXPECT_EQ(failures.goals.size(), 1u);
}

TEST(TrackDrive, ClearAheadIsTheNearestReturnInTheBodysStrip) {
  // Walls 0.65 m either side, one 2 m ahead of the laser, which sits 0.2 m ahead of base_link.
  const LaserScan scan = scanOf([](double a) {
    const double s = std::abs(std::sin(a)), c = std::cos(a);
    double r = s > 0.05 ? 0.65 / s : 5.0;
    if (c > 0.05) r = std::min(r, 2.0 / c);
    return static_cast<float>(r);
  });
  const Pose2D mount{0.2, 0.0, 0.0};
  EXPECT_NEAR(clearAhead(scan, mount, 0.32), 2.2, 0.01);
  EXPECT_LT(clearAhead(scan, mount, 0.7), 0.3) << "the side walls, once in the strip";
  EXPECT_NEAR(clearAhead(scanOf([](double) { return 5.0f; }), mount, 0.32), 5.2, 0.01);
  EXPECT_TRUE(std::isinf(clearAhead(scanOf([](double) { return NAN; }), mount, 0.32)));
}

TEST(TrackDrive, PathFollowerReversesAlongAPath) {
  PathFollower f;
  TrackGeometry g;
  f.setPath({Pose2D{0, 0, 0}, Pose2D{-0.5, 0.0, 0}, Pose2D{-1.0, 0.2, 0}});
  Pose2D pose;
  for (int k = 0; k < 60 && !f.reached(pose, 0.1); ++k) drive(f.command(g, pose, 0.3, -0.3, 1.0), 0.1, &pose);
  EXPECT_TRUE(f.reached(pose, 0.1));
  EXPECT_LT(std::abs(normalizeAngle(pose.yaw)), 0.6) << "it reversed; it did not turn around";
}

TEST(BackOff, WithNoRoomToTurnItReversesFurtherAlongTheTrailUpToItsBound) {
  // A corridor 1.3 m wide: the robot cannot turn anywhere in it (0.7 m sweep), so Back Off keeps
  // reversing along the trail, 0.4 m at a time, up to max_distance 2.4 m, then gives up.
  BackOffRig r;
  for (int k = 0; k <= 60; ++k) r.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{1.0, 0.0, 0.0};
  r.scan = scanOf([](double a) {
    const double s = std::abs(std::sin(a));
    return s > 0.2 ? static_cast<float>(std::min(5.0, 0.65 / s)) : 5.0f;
  });
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double min_x = r.pose.x;
  for (int n = 0; st == Status::kRunning && n < 400; ++n) {
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);  // as the nodelet does with every odometry message
    min_x = std::min(min_x, r.pose.x);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_NEAR(min_x, 1.0 - 2.4, 0.06) << "six reversals of 0.4 m";
  EXPECT_NEAR(r.pose.y, 0.0, 0.02);
}

TEST(BackOff, ATurnTheCollisionGuardRefusesSendsItFurtherBackLikeOneTheScanRefuses) {
  // The scan is open all round, but the guard (which remembers the blind side) refuses every turn
  // in place: Back Off reverses 0.4 m at a time up to max_distance 2.4 m, and never turns there.
  BackOffRig r;
  for (int k = 0; k <= 60; ++k) r.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{1.0, 0.0, 0.0};
  r.scan = scanOf([](double) { return 5.0f; });
  int refused = 0;
  r.in.safe = [&refused](const TrackCommand& c) {
    const bool turn = std::abs(c.left - c.right) > 1e-9;
    refused += turn;
    return !turn;
  };
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  double min_x = r.pose.x;
  for (int n = 0; st == Status::kRunning && n < 400; ++n) {
    EXPECT_FALSE(std::abs(c.left - c.right) > 1e-9 && std::abs(c.left + c.right) < 1e-9) << "a turn in place was sent";
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    min_x = std::min(min_x, r.pose.x);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_EQ(st, Status::kDeclined);
  EXPECT_NEAR(min_x, 1.0 - 2.4, 0.06);
  EXPECT_EQ(refused, 6) << "asked once after each reversal";
  // Where the guard allows it, the same Back Off turns.
  r.in.safe = [](const TrackCommand&) { return true; };
  r.in.time += 40.0;  // out of the retry window
  st = r.b.start(r.in, &c);
  for (int n = 0; st == Status::kRunning && n < 400; ++n) {
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);
    r.in.time += 0.1;
    st = r.b.step(r.in, &c);
  }
  EXPECT_GT(std::abs(normalizeAngle(r.pose.yaw)), 1.0) << "it turned round";
}

TEST(BackOff, BoxedInByTheGuardItEndsAtOnceAndLeavesTheWayForwardToTheOthers) {
  // A pocket: the guard (the map's walls behind and beside) lets only forward motion through. Back
  // Off's run used to push into it for max_time, and Stuck, raised by the hold, brought it back.
  BackOffRig r;
  for (int k = 0; k <= 60; ++k) r.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{1.0, 0.0, 0.0};
  r.scan = scanOf([](double) { return 5.0f; });
  int asked = 0;
  r.in.safe = [&asked](const TrackCommand& c) {
    ++asked;
    return c.left > 0.0 && c.right > 0.0;
  };
  TrackCommand c;
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined) << "no way back and no turn: it ends in its first cycle";
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);
  EXPECT_GT(asked, 0);
  // Stuck is still set: started again every cycle, it declines without moving, and never counts
  // these as tries that failed (the operator is asked for runs that moved).
  for (int k = 0; k < 20; ++k) {
    r.in.time += 0.1;
    EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined);
    EXPECT_EQ(c.left, 0.0);
  }
  EXPECT_TRUE(r.b.helpRequest().empty());
  // Driven 0.4 m forward by the others, the pocket is behind it and it may try again: the trail
  // now leads back the way it came, and the guard allows that.
  r.pose = Pose2D{1.4, 0.0, 0.0};
  for (int k = 0; k <= 8; ++k) r.trail.add(Pose2D{1.0 + 0.05 * k, 0.0, 0.0});
  r.in.safe = [](const TrackCommand&) { return true; };
  EXPECT_EQ(r.b.start(r.in, &c), Status::kRunning);
  EXPECT_LT(c.left + c.right, 0.0) << "reversing";
  r.b.halt();
  // Boxed again, the same place after the retry window (30 s) counts as new.
  r.in.safe = [](const TrackCommand& cmd) { return cmd.left > 0.0 && cmd.right > 0.0; };
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined);
  r.in.safe = [](const TrackCommand&) { return true; };
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined) << "within the window, near where it was boxed";
  r.in.time += 31.0;
  EXPECT_EQ(r.b.start(r.in, &c), Status::kRunning);
}

TEST(BackOff, WhereTheScansCircleLeavesNoTurnItTurnsTheWayTheGuardLetsTheBodyThrough) {
  // Wedged in a corner, a wall 0.5 m off on the left (inside the 0.7 m circle a turn on the spot
  // needs on the scan), the opening on the right. The guard, which checks the body's box itself,
  // refuses every way back and the turn right, the short way to the opening, but lets the turn left
  // through. A mission's robot stood so for its last 5 minutes, asking the operator every 35 s.
  BackOffRig r;
  for (int k = 0; k <= 60; ++k) r.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{1.0, 0.0, 0.0};
  r.scan = scanOf([](double a) { return a < -0.3 ? 5.0f : 0.5f; });
  r.in.safe = [](const TrackCommand& c) { return c.left < 0.0 && c.right > 0.0; };  // left on the spot only
  TrackCommand first;
  r.run(&first);
  EXPECT_LT(first.left, 0.0) << "it turns left, the long way round";
  EXPECT_GT(first.right, 0.0);
  EXPECT_NEAR(normalizeAngle(r.pose.yaw + 1.35), 0.0, 0.15) << "to the opening on the right, at -1.35 rad";
  EXPECT_TRUE(r.b.helpRequest().empty());
  // Where the guard lets no turn through either, it is boxed in as before: it ends at once.
  BackOffRig boxed;
  for (int k = 0; k <= 60; ++k) boxed.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  boxed.pose = Pose2D{1.0, 0.0, 0.0};
  boxed.scan = r.scan;
  boxed.in.safe = [](const TrackCommand&) { return false; };
  TrackCommand c;
  EXPECT_EQ(boxed.b.start(boxed.in, &c), Status::kDeclined);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_EQ(c.right, 0.0);
}

namespace {
/** The front laser's scan from `laser` of the segments (beyond 5 m: +Inf). */
LaserScan castScan(const std::vector<fixtures::Segment>& walls, const Pose2D& laser) {
  return scanOf([&](double a) {
    const double dx = std::cos(laser.yaw + a), dy = std::sin(laser.yaw + a);
    double best = std::numeric_limits<double>::infinity();
    for (const fixtures::Segment& w : walls) {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0, den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double qx = w.x0 - laser.x, qy = w.y0 - laser.y;
      const double t = (qx * ey - qy * ex) / den, u = (qx * dy - qy * dx) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    return static_cast<float>(best < 5.0 ? best : std::numeric_limits<double>::infinity());
  });
}

/**
 * Back Off among walls as the autonomy nodelet runs it: the real collision guard, on the walls as
 * the map's, judges every command (with `guard_trail`, as the nodelet passes its trail), and the
 * front laser's scan is the one the walls cast.
 */
struct WalledBackOff {
  std::vector<fixtures::Segment> walls;
  std::vector<rugbot_perception::Point3> wall_points;
  CollisionGuard guard;
  BackOffRig r;
  WalledBackOff(std::vector<fixtures::Segment> segments, const Pose2D& start, bool guard_trail)
      : walls(std::move(segments)), wall_points(fixtures::pointsOf(walls)) {
    guard.setMapWalls(wall_points);
    r.pose = start;
    r.in.laser_mount = Pose2D{0.2, 0.0, 0.0};
    const Trail* trail = guard_trail ? &r.trail : nullptr;
    r.in.safe = [this, trail](const TrackCommand& c) { return guard.safe(c, r.pose, trail); };
    r.in.safe_from = [this, trail](const TrackCommand& c, const Pose2D& p) { return guard.safe(c, p, trail); };
    r.in.clearance = [this](const Pose2D& p) { return guard.clearance(p); };
    rescan();
  }
  WalledBackOff(const WalledBackOff&) = delete;  // the rig's callbacks point into it
  void rescan() { r.scan = castScan(walls, compose(r.pose, r.in.laser_mount)); }
};
}  // namespace

TEST(BackOff, WedgedAtASlantWithItsTailAtAWallItPlansSlowArcsOutToWhereItTurns) {
  // A mission's robot stood so for its last 4 minutes (the yellow arena, by wall_7 and wall_8): it
  // faced a wall 0.25 m ahead, a wall on its right running past it at 9 deg, 3 cm off its tail's
  // corner and 16 cm off the flippers'. Straight back, the tail closes on the wall; a turn on the
  // spot at the full rate swings a corner into one wall or the other; the scan's circle holds
  // both. The real guard, on the walls as the map's, judges every command, as in the nodelet.
  WalledBackOff w(fixtures::wedgedCorner(), Pose2D{0.44, -0.15, -81 * kDeg}, false);
  BackOffRig& r = w.r;
  // Its trail: it had come south 0.25 m off the wall, turned left on the spot and driven on; Back
  // Off had reversed along that, but cut the turn and ended 0.2 m beside the trail, at the wall.
  for (int k = 0; k <= 20; ++k) r.trail.add(Pose2D{0.66, 0.91 - 0.05 * k, -90 * kDeg});
  const TrackGeometry g;
  ASSERT_FALSE(r.in.safe(g.command(-0.25, 0.0))) << "straight back is refused";
  ASSERT_FALSE(r.in.safe(g.command(0.0, 0.8)));
  ASSERT_FALSE(r.in.safe(g.command(0.0, -0.8)));
  const Pose2D start = r.pose;
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  int n = 0;
  for (; st == Status::kRunning && n < 600; ++n) {
    c = w.guard.guard(c, r.pose);  // as the autonomy nodelet does
    drive(c, 0.1, &r.pose);
    r.in.time += 0.1;
    w.rescan();
    st = r.b.step(r.in, &c);
    for (const auto& p : w.wall_points) {  // the body's box, flippers included, never touches a wall
      double bx, by;
      toLocal(r.pose, p.x, p.y, &bx, &by);
      ASSERT_FALSE(bx > -0.30 && bx < 0.56 && by > -0.32 && by < 0.32) << "touched at (" << p.x << ", " << p.y << ")";
    }
  }
  EXPECT_NE(st, Status::kRunning) << "bounded";
  EXPECT_TRUE(r.b.helpRequest().empty()) << r.b.helpRequest();
  EXPECT_GT(normalizeAngle(r.pose.yaw - start.yaw), 60 * kDeg)
      << "it turned to the open side, at (" << r.pose.x << ", " << r.pose.y << ", " << r.pose.yaw / kDeg << " deg)";
  EXPECT_GT(r.pose.x, start.x + 0.05) << "away from the wall its tail was at";
  // From there the guard lets it turn on the spot: it is out of the corner.
  EXPECT_TRUE(r.in.safe(g.command(0.0, 0.8)) || r.in.safe(g.command(0.0, -0.8)));
}

TEST(BackOff, InAPocketTooNarrowToTurnItBacksAlongTheTrailToWhereATurnFits) {
  // The robot came north past the pocket's mouth and east into it, 1.4 m wide and 2 m deep, and
  // stopped 0.3 m before its end wall. Back Off reverses along the trail until a turn fits, out of
  // the pocket, and turns to the opening there; the real guard on the walls judges every command.
  WalledBackOff w(fixtures::northEastPocket(), Pose2D{3.2, 2.2, 0.0}, true);
  BackOffRig& r = w.r;
  for (int k = 0; k <= 16; ++k) r.trail.add(Pose2D{1.2, 1.4 + 0.05 * k, 90 * kDeg});
  for (int k = 0; k <= 40; ++k) r.trail.add(Pose2D{1.2 + 0.05 * k, 2.2, 0.0});
  ASSERT_FALSE(r.in.front_scan && turnInPlaceClear(r.scan, r.in.laser_mount, 0.7)) << "no turn fits at the start";
  TrackCommand c;
  Status st = r.b.start(r.in, &c);
  int n = 0;
  for (; st == Status::kRunning && n < 900; ++n) {
    c = w.guard.guard(c, r.pose, nullptr, &r.trail);  // as the autonomy nodelet does
    drive(c, 0.1, &r.pose);
    r.trail.add(r.pose);  // as the nodelet does with every odometry message
    r.in.time += 0.1;
    w.rescan();
    st = r.b.step(r.in, &c);
  }
  EXPECT_NE(st, Status::kRunning) << "bounded";
  EXPECT_TRUE(r.b.helpRequest().empty()) << r.b.helpRequest();
  EXPECT_GT(std::abs(normalizeAngle(r.pose.yaw)), 60 * kDeg)
      << "it turned out of the pocket's direction, at (" << r.pose.x << ", " << r.pose.y << ", " << r.pose.yaw / kDeg
      << " deg)";
}

TEST(BackOff, BoxedInAgainWhereItWasOnceTheWindowIsOverItAsksTheOperator) {
  // Nothing got it out in the retry window (the default behaviour's way forward was blocked too):
  // it stood silent for good before; now it is the operator's turn.
  BackOffRig r;
  for (int k = 0; k <= 60; ++k) r.trail.add(Pose2D{-2.0 + 0.05 * k, 0.0, 0.0});
  r.pose = Pose2D{1.0, 0.0, 0.0};
  r.scan = scanOf([](double) { return 5.0f; });
  r.in.safe = [](const TrackCommand&) { return false; };
  TrackCommand c;
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined);
  r.in.time += 31.0;
  r.pose = Pose2D{1.1, 0.05, 0.1};  // nudged, but no farther than the box's radius
  EXPECT_EQ(r.b.start(r.in, &c), Status::kFinished);
  EXPECT_EQ(c.left, 0.0);
  EXPECT_NE(r.b.helpRequest().find("needs the operator"), std::string::npos) << r.b.helpRequest();
  // Boxed in somewhere else after the window is a first time: no help asked.
  r.b.halt();
  r.in.time += 31.0;
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined) << "boxed in here first";
  r.in.time += 31.0;
  r.pose = Pose2D{2.0, 0.0, 0.0};
  EXPECT_EQ(r.b.start(r.in, &c), Status::kDeclined);
  EXPECT_TRUE(r.b.helpRequest().empty()) << r.b.helpRequest();
}

TEST(Trail, BackingAlongItRetracesIt) {
  Trail t(0.05, 3.0);
  for (int k = 0; k <= 20; ++k) t.add(Pose2D{0.06 * k, 0.0, 0.0});
  EXPECT_EQ(t.points().size(), 21u);
  for (int k = 19; k >= 10; --k) t.add(Pose2D{0.06 * k + 0.01, 0.0, 0.0});
  EXPECT_EQ(t.points().size(), 11u);
  EXPECT_NEAR(t.points().back().x, 0.6, 1e-9);
  EXPECT_NEAR(t.length(), 0.6, 1e-9) << "how far back the way it came is known";
  t.clear();
  EXPECT_EQ(t.length(), 0.0);
}
