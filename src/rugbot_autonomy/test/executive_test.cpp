// SPDX-License-Identifier: BSD-3-Clause
// The executive's timing, cycle by cycle on a clock of its own: stop and teleop at once, stale data
// to a standstill, the PlannerTimer flag, a guard hold turned into Stuck and then a forget, a help
// request stopping the autonomy. (These were checked only by a five-sim-minute rostest before.)
#include "rugbot_autonomy/executive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rugbot_autonomy;
using rugbot_perception::Flag;
using rugbot_perception::LaserScan;
using rugbot_perception::Situation;
using Mode = Supervisor::Mode;

namespace {
/** Drives a fixed command; handles `flag`; asks for help at its `help_after`-th step (0: never). */
class Driver : public Behaviour {
 public:
  Driver(double priority, Flag flag, TrackCommand cmd, int help_after = 0)
      : p_(priority), flag_(flag), cmd_(cmd), help_after_(help_after) {}
  int runs = 0;

 protected:
  double defaultPriority() const override { return p_; }
  double defaultFlagPriority(Flag f) const override { return f == flag_ ? 1.0 : 0.0; }
  Status onRunning(const BehaviourInput&, TrackCommand* cmd) override {
    *cmd = cmd_;
    if (++runs == help_after_) requestHelp("cannot get out");
    return Status::kFinished;
  }

 private:
  double p_;
  Flag flag_;
  TrackCommand cmd_;
  int help_after_;
};

/** A 240 deg scan with a wall across the way `d` metres ahead of the laser. */
LaserScan wallAhead(double d) {
  LaserScan s;
  s.angle_min = static_cast<float>(-120 * M_PI / 180);
  s.angle_increment = static_cast<float>(240 * M_PI / 180 / 681);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  for (int i = 0; i < 682; ++i) {
    const double c = std::cos(s.angle_min + s.angle_increment * i);
    s.ranges.push_back(c > 0.05 && d / c < 5.6 ? static_cast<float>(d / c) : INFINITY);
  }
  return s;
}

bool has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

/** An executive over one driving behaviour and a guard, fed a fresh Situation every cycle. */
struct Rig {
  explicit Rig(TrackCommand cmd = {0.2, 0.2, 0.0}, int help_after = 0, Flag flag = Flag::kObstacle)
      : driver(1.0, flag, cmd, help_after) {
    driver.initialize("driver", MapParameterSource{});
    selector = std::make_unique<BehaviourSelector>(SelectorParams{}, std::vector<Behaviour*>{&driver}, &driver);
    exec = std::make_unique<Executive>(ExecutiveParams{}, selector.get(), &guard);
  }
  ExecutiveStep cycle(double now) {
    exec->situation(Situation{}, now);
    ExecutiveInput in;
    in.pose = &pose;
    in.trail = &trail;
    return exec->step(in, now);
  }
  Driver driver;
  CollisionGuard guard;
  std::unique_ptr<BehaviourSelector> selector;
  std::unique_ptr<Executive> exec;
  Pose2D pose;
  Trail trail;
};
}  // namespace

TEST(Executive, StoppedAtLaunchDrivesOnStartAndStopsAtOnce) {
  Rig rig;
  ExecutiveStep s = rig.cycle(0.0);
  EXPECT_EQ(s.mode, Mode::kStopped);
  EXPECT_FALSE(s.drive);  // the driver's deadman has it; nothing is sent
  rig.exec->start(0.0);
  s = rig.cycle(0.1);
  EXPECT_EQ(s.mode, Mode::kRunning);
  ASSERT_TRUE(s.drive);
  EXPECT_DOUBLE_EQ(s.command.left, 0.2);
  EXPECT_EQ(s.winner, &rig.driver);
  rig.exec->stop();
  EXPECT_EQ(rig.exec->mode(), Mode::kStopped);  // before any further cycle
  s = rig.cycle(0.2);
  EXPECT_EQ(s.mode, Mode::kStopped);
  EXPECT_FALSE(s.drive);
  EXPECT_EQ(rig.driver.runs, 1);
}

TEST(Executive, TeleopTakesOverOnceAndAutonomyResumesOnlyOnStart) {
  Rig rig;
  rig.exec->start(0.0);
  rig.cycle(0.1);
  EXPECT_TRUE(rig.exec->teleop());   // the take-over: the nodelet publishes the state at once
  EXPECT_FALSE(rig.exec->teleop());  // every further teleop command is no new take-over
  for (double t = 0.2; t < 5.0; t += 0.1) {
    const ExecutiveStep s = rig.cycle(t);
    EXPECT_EQ(s.mode, Mode::kTeleop);
    EXPECT_FALSE(s.drive);
  }
  rig.exec->start(5.0);
  EXPECT_EQ(rig.cycle(5.1).mode, Mode::kRunning);
}

TEST(Executive, StaleSituationScanOrOdometryStandsTheRobotStill) {
  Rig rig;
  rig.exec->start(0.0);
  rig.exec->situation(Situation{}, 1.0);
  ExecutiveStep s = rig.exec->step(ExecutiveInput{}, 1.4);
  EXPECT_EQ(s.mode, Mode::kRunning);
  s = rig.exec->step(ExecutiveInput{}, 1.6);  // 0.6 s since the Situation
  EXPECT_EQ(s.mode, Mode::kStale);
  EXPECT_TRUE(s.drive);
  EXPECT_DOUBLE_EQ(s.command.left, 0.0);
  EXPECT_DOUBLE_EQ(s.command.right, 0.0);
  // Situations keep coming, but the scan behind them stopped: stale too.
  rig.exec->scanArrived(2.0);
  rig.exec->situation(Situation{}, 2.0);
  EXPECT_EQ(rig.exec->step(ExecutiveInput{}, 2.0).mode, Mode::kRunning);
  rig.exec->situation(Situation{}, 2.7);
  EXPECT_EQ(rig.exec->step(ExecutiveInput{}, 2.7).mode, Mode::kStale);
  rig.exec->scanArrived(2.8);
  rig.exec->situation(Situation{}, 2.8);
  EXPECT_EQ(rig.exec->step(ExecutiveInput{}, 2.8).mode, Mode::kRunning);
  // Odometry too, once it came (issue 40): the guard places what it remembers by it.
  rig.exec->odometryArrived(3.0);
  rig.exec->scanArrived(3.6);
  rig.exec->situation(Situation{}, 3.6);
  const ExecutiveStep s2 = rig.exec->step(ExecutiveInput{}, 3.6);
  EXPECT_EQ(s2.mode, Mode::kStale) << "odometry 0.6 s old";
  EXPECT_DOUBLE_EQ(s2.command.left, 0.0);
  rig.exec->odometryArrived(3.7);
  rig.exec->scanArrived(3.7);
  rig.exec->situation(Situation{}, 3.7);
  EXPECT_EQ(rig.exec->step(ExecutiveInput{}, 3.7).mode, Mode::kRunning) << "and on again when it returns";
}

TEST(Executive, PlannerTimerRisesEveryPeriodAndFallsOnceItsBehaviourRan) {
  Rig rig({0.2, 0.2, 0.0}, 0, Flag::kPlannerTimer);  // the driver is the Motion Planner here
  rig.exec->start(10.0);                            // due at 13 s
  EXPECT_FALSE(has(rig.cycle(12.9).flags_set, "planner_timer"));
  EXPECT_TRUE(has(rig.cycle(13.0).flags_set, "planner_timer"));  // raised, and the driver won
  EXPECT_FALSE(has(rig.cycle(13.1).flags_set, "planner_timer"));
  EXPECT_FALSE(has(rig.cycle(15.9).flags_set, "planner_timer"));
  EXPECT_TRUE(has(rig.cycle(16.0).flags_set, "planner_timer"));
}

TEST(Executive, AGuardHoldRaisesStuckThenForgetsTheBlindSide) {
  Rig rig;  // drives straight on
  rig.guard.addScan(wallAhead(0.45), Pose2D{0.2, 0.0, 0.0}, 0.0);  // 0.65 m ahead of base_link
  ASSERT_FALSE(rig.guard.safe(TrackCommand{0.2, 0.2, 0.0}, rig.pose));
  rig.exec->start(0.0);
  ExecutiveStep s = rig.cycle(0.125);  // cycles 1/8 s apart: exact in binary
  EXPECT_TRUE(s.blocked);
  EXPECT_DOUBLE_EQ(s.command.left, 0.0);
  EXPECT_FALSE(has(s.flags_set, "stuck"));
  double stuck_at = -1.0, forgot_at = -1.0;
  for (int k = 2; k <= 80 && forgot_at < 0.0; ++k) {
    const double t = 0.125 * k;
    s = rig.cycle(t);
    if (stuck_at < 0.0 && has(s.flags_set, "stuck")) stuck_at = t;
    if (!s.warnings.empty()) forgot_at = t;
  }
  // Held from 0.125 s: Stuck from stuck_after (2 s) on, the forget past 3 x stuck_after.
  EXPECT_DOUBLE_EQ(stuck_at, 2.125);
  EXPECT_DOUBLE_EQ(forgot_at, 6.25);
  EXPECT_TRUE(rig.guard.relearning());
  EXPECT_EQ(s.mode, Mode::kRunning);
}

TEST(Executive, ADrivingRobotIsNeverHeld) {
  Rig rig;
  rig.exec->start(0.0);
  for (int k = 1; k <= 100; ++k) {
    const ExecutiveStep s = rig.cycle(0.1 * k);
    ASSERT_FALSE(s.blocked);
    ASSERT_FALSE(has(s.flags_set, "stuck")) << "at " << 0.1 * k << " s";
  }
}

TEST(Executive, AHelpRequestStopsTheAutonomyUntilStart) {
  Rig rig({0.2, 0.2, 0.0}, /*help_after=*/3);
  rig.exec->start(0.0);
  rig.cycle(0.1);
  rig.cycle(0.2);
  const ExecutiveStep s = rig.cycle(0.3);
  EXPECT_EQ(s.mode, Mode::kStopped);
  EXPECT_TRUE(s.drive);  // one zero command, now
  EXPECT_DOUBLE_EQ(s.command.left, 0.0);
  EXPECT_EQ(s.help, "driver: cannot get out");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(rig.exec->mode(), Mode::kStopped);
  EXPECT_EQ(rig.cycle(0.4).help, "driver: cannot get out");  // it stays on the operator's screen
  rig.exec->start(0.5);
  EXPECT_EQ(rig.exec->help(), "");
  EXPECT_EQ(rig.cycle(0.6).mode, Mode::kRunning);
}

TEST(Executive, RejectsBadParameters) {
  CollisionGuard guard;
  Driver d(1.0, Flag::kObstacle, {});
  d.initialize("d", MapParameterSource{});
  BehaviourSelector sel(SelectorParams{}, {&d}, &d);
  ExecutiveParams p;
  p.stuck_after = 0.0;
  EXPECT_THROW(Executive(p, &sel, &guard), std::invalid_argument);
  EXPECT_THROW(Executive(ExecutiveParams{}, nullptr, &guard), std::invalid_argument);
}
