// SPDX-License-Identifier: BSD-3-Clause
// The escape planner on the real collision guard: out of the corner a mission's robot was wedged
// in, each arc let through from every cycle's pose along it; nothing where the body is boxed in.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "rugbot_autonomy/collision_guard.h"
#include "rugbot_autonomy/escape_planner.h"
#include "test_walls.h"

using namespace rugbot_autonomy;
namespace fixtures = rugbot_autonomy::testing;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Rig {
  CollisionGuard guard;
  TrackGeometry g;
  int checks = 0;
  explicit Rig(const std::vector<fixtures::Segment>& walls) { guard.setMapWalls(fixtures::pointsOf(walls)); }
  EscapePlanner::Safe safe() {
    return [this](const TrackCommand& c, const Pose2D& p) {
      ++checks;
      return guard.safe(c, p);
    };
  }
  EscapePlanner::Clearance clearance() const {
    return [this](const Pose2D& p) { return guard.clearance(p); };
  }
  /** A turn on the spot at 0.8 rad/s, either way, clear for the guard's horizon. */
  EscapePlanner::Goal turnable() const {
    return [this](const Pose2D& p) { return guard.safe(g.command(0.0, 0.8), p) || guard.safe(g.command(0.0, -0.8), p); };
  }
};
}  // namespace

TEST(EscapePlanner, FindsSlowArcsOutOfTheCornerEachClearFromEveryCyclesPose) {
  Rig r(fixtures::wedgedCorner());
  const Pose2D start{0.44, -0.15, -81 * kDeg};
  ASSERT_FALSE(r.turnable()(start));
  ASSERT_FALSE(r.guard.safe(r.g.command(-0.2, 0.0), start)) << "straight back closes on the wall";
  const EscapeParams params;
  const EscapePlanner planner(params, r.g);
  const auto arcs = planner.plan(start, r.safe(), r.clearance(), r.turnable());
  ASSERT_FALSE(arcs.empty());
  EXPECT_LE(r.checks, params.max_poses * 34 * 3) << "within its budget";
  // Driven cycle by cycle, the guard lets every command through, as it would in the nodelet.
  Pose2D at = start;
  for (const auto& a : arcs) {
    const double v = r.g.speed(a.cmd), w = r.g.turnRate(a.cmd);
    EXPECT_LE(std::abs(v), params.speed + 1e-9);
    EXPECT_LE(std::abs(w), params.turn_rate + 1e-9);
    for (double t = 0.0; t < a.duration - 1e-9; t += params.cycle) {
      EXPECT_TRUE(r.guard.safe(a.cmd, compose(at, alongArc(v, w, t)))) << "arc " << (&a - arcs.data()) << " at " << t << " s";
    }
    at = compose(at, alongArc(v, w, a.duration));
    EXPECT_LE(std::hypot(at.x - start.x, at.y - start.y), params.reach + 1e-9);
  }
  EXPECT_TRUE(r.turnable()(at)) << "out at (" << at.x << ", " << at.y << ", " << at.yaw / kDeg << " deg)";
  EXPECT_GT(at.x, start.x) << "away from the wall the tail was at";
}

TEST(EscapePlanner, PlansNothingWhereTheStartIsOutAlreadyOrTheBodyIsBoxedIn) {
  Rig open({{3.0, -3.0, 3.0, 3.0}});
  EXPECT_TRUE(EscapePlanner().plan(Pose2D{}, open.safe(), open.clearance(), open.turnable()).empty());
  EXPECT_EQ(open.checks, 0) << "no search where the start is out";
  // Walls 2 cm off all four sides of the body's box: nothing moves at all.
  Rig boxed({{-0.32, -0.34, 0.58, -0.34}, {-0.32, 0.34, 0.58, 0.34}, {-0.32, -0.34, -0.32, 0.34}, {0.58, -0.34, 0.58, 0.34}});
  EscapeParams params;
  params.max_poses = 50;
  EXPECT_TRUE(EscapePlanner(params).plan(Pose2D{}, boxed.safe(), boxed.clearance(), boxed.turnable()).empty());
  EXPECT_LE(boxed.checks, 34) << "only the start's arcs, all refused";
}

TEST(EscapePlanner, RejectsBadParameters) {
  for (auto bad : {&EscapeParams::speed, &EscapeParams::turn_rate, &EscapeParams::duration, &EscapeParams::cycle, &EscapeParams::reach}) {
    EscapeParams p;
    p.*bad = 0.0;
    EXPECT_THROW(EscapePlanner{p}, std::invalid_argument);
  }
  EscapeParams p;
  p.max_poses = 0;
  EXPECT_THROW(EscapePlanner{p}, std::invalid_argument);
}
