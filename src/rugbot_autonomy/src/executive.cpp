// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/executive.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::Flag;

void ExecutiveParams::validate() const {
  if (!(stale_timeout > 0.0)) throw std::invalid_argument("stale_timeout must be > 0 s");
  if (!(planner_period > 0.0)) throw std::invalid_argument("planner/period must be > 0 s");
  if (!(stuck_after > 0.0)) throw std::invalid_argument("guard/stuck_after must be > 0 s");
  if (!(body_half_width > 0.0)) throw std::invalid_argument("the body's half width must be > 0 m");
}

Executive::Executive(const ExecutiveParams& params, BehaviourSelector* selector, CollisionGuard* guard)
    : params_(params), selector_(selector), guard_(guard), supervisor_(params.stale_timeout) {
  params_.validate();
  if (!selector_ || !guard_) throw std::invalid_argument("the executive needs a selector and a guard");
}

void Executive::start(double now) {
  supervisor_.start();
  help_.clear();
  blocked_since_ = -1.0;
  planner_due_ = now + params_.planner_period;
}

void Executive::stop() {
  supervisor_.stop();
  selector_->reset();
}

bool Executive::teleop() {
  if (supervisor_.mode() == Supervisor::Mode::kTeleop) return false;
  selector_->reset();
  supervisor_.teleop();
  return true;
}

void Executive::situation(const rugbot_perception::Situation& s, double now) {
  situation_ = s;
  last_situation_ = now;
}

void Executive::scanArrived(double now) {
  last_scan_ = now;
  have_scan_ = true;
}

void Executive::odometryArrived(double now) {
  last_odometry_ = now;
  have_odometry_ = true;
}

std::vector<std::string> Executive::flagsSet() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < rugbot_perception::kNumFlags; ++i)
    if (situation_.flags[i].set) names.push_back(rugbot_perception::flagName(static_cast<Flag>(i)));
  return names;
}

ExecutiveStep Executive::step(const ExecutiveInput& in, double now) {
  ExecutiveStep out;
  // Stale when the Situation, the scan behind it or the odometry the guard places things with
  // stopped coming (each once it came: a stack without odometry runs unguarded, as it did).
  double oldest = last_situation_;
  if (have_scan_) oldest = std::min(oldest, last_scan_);
  if (have_odometry_) oldest = std::min(oldest, last_odometry_);
  supervisor_.sensorData(oldest);
  out.mode = supervisor_.update(now);
  const bool running = out.mode == Supervisor::Mode::kRunning;
  // The paper's PlannerTimer flag: raised every planner period, lowered once the planner ran.
  auto& timer_flag = situation_[Flag::kPlannerTimer];
  timer_flag.set = running && now >= planner_due_;
  timer_flag.severity = timer_flag.set ? 1.0 : 0.0;
  if (running && blocked_since_ >= 0.0 && now - blocked_since_ >= params_.stuck_after) {
    // Held for a while: the robot is stuck even if it never pushed against anything.
    auto& stuck = situation_[Flag::kStuck];
    stuck.set = true;
    stuck.severity = stuck.directional[0] = 1.0;
  }
  out.flags_set = flagsSet();
  out.help = help_;
  out.drive = out.mode == Supervisor::Mode::kStale;  // zero speed on stale data
  if (!running) return out;

  BehaviourInput bin;
  bin.situation = &situation_;
  bin.front_scan = in.front_scan;
  bin.time = now;
  bin.pose = in.pose;
  bin.laser_mount = in.laser_mount;
  bin.body_half_width = params_.body_half_width;
  bin.trail = in.trail;
  bin.plan = in.plan;
  bin.planner = in.planner;
  if (in.pose) {
    const Pose2D pose = *in.pose;
    const Trail* trail = in.trail;
    bin.safe = [this, pose, trail](const TrackCommand& c) { return guard_->safe(c, pose, trail); };
    bin.safe_from = [this, trail](const TrackCommand& c, const Pose2D& p) { return guard_->safe(c, p, trail); };
    bin.clearance = [this](const Pose2D& p) { return guard_->clearance(p); };
  }
  const Selection sel = selector_->cycle(bin);
  out.drive = true;
  bool blocked = false;
  TrackCommand command = in.pose ? guard_->guard(sel.command, *in.pose, &blocked, in.trail) : sel.command;
  // After a forget the guard lets only forward arcs through; a behaviour that only reverses or
  // turns would be held for good, so the robot creeps forward to relearn, unless forward is
  // where the trouble is.
  const bool forward_trouble = situation_[Flag::kDitch].set || situation_[Flag::kRollPitch].set;
  TrackCommand creep;
  if (blocked && !forward_trouble && guard_->relearnCreep(*in.pose, &creep)) {
    creep.flipper = sel.command.flipper;
    command = creep;
    blocked = false;
  }
  out.guarded = command.left != sel.command.left || command.right != sel.command.right;
  out.blocked = blocked;
  // Held back: blocked, or let through only at a crawl that moves nothing (the dead end's
  // balance of Eq. (2)-(3) against the guard). Or standing still where nothing asked for it:
  // Eq. (2)-(3) with an obstacle straight ahead and both sides free command zero for ever, and
  // the Situation's Stuck is for a robot that does not move when driven. Victim Found's wait
  // (not interruptible) is a deliberate stop.
  const bool crawl = std::max(std::abs(command.left), std::abs(command.right)) < 0.02;
  const bool guard_held = blocked || (out.guarded && crawl);
  trackHold(guard_held, guard_held || (crawl && sel.winner->interruptible()), now, &out);
  if (timer_flag.set && sel.winner->handles(Flag::kPlannerTimer)) planner_due_ = now + params_.planner_period;
  out.winner = sel.winner;
  out.unfinished = sel.winner->sequenceUnfinished();
  out.suitability = sel.suitability;
  if (!sel.winner->helpRequest().empty()) {
    help_ = sel.winner->name() + ": " + sel.winner->helpRequest();
    out.warnings.push_back("stopped: " + help_);
    stop();
    command = TrackCommand{};
    out.mode = Supervisor::Mode::kStopped;
    out.help = help_;
  }
  out.command = command;
  return out;
}

void Executive::trackHold(bool guard_held, bool held, double now, ExecutiveStep* out) {
  if (!held) {
    blocked_since_ = -1.0;
  } else if (blocked_since_ < 0.0) {
    blocked_since_ = now;
  } else if (guard_held && now - blocked_since_ > 3.0 * params_.stuck_after && guard_->points() > 0) {
    // Held for long: what the guard remembers of the blind side may be the world shifted by
    // slip (belts pushing a wall). Look again instead of freezing for good; until the robot has
    // driven forward a little, the guard lets nothing reverse or turn on the spot into the blind
    // side, so Back Off asks the operator rather than reverse into a wall that was real.
    char why[120];
    std::snprintf(why, sizeof why, "the collision guard held the robot %.1f s; forgetting its memory of the blind side",
                  now - blocked_since_);
    out->warnings.push_back(why);
    guard_->forget();
    blocked_since_ = now;  // once per hold: the next forget only if it holds as long again
  }
}

}  // namespace rugbot_autonomy
