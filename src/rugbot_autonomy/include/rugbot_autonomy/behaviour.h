// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <functional>
#include <string>

#include "rugbot_autonomy/parameter_source.h"
#include "rugbot_autonomy/plan.h"
#include "rugbot_autonomy/pose2d.h"
#include "rugbot_perception/laser_scan.h"
#include "rugbot_perception/situation.h"

namespace rugbot_autonomy {

/** @brief Track command a behaviour produces: speeds [m/s], flipper angle [rad]. */
struct TrackCommand {
  double left = 0.0;
  double right = 0.0;
  double flipper = 0.0;
};

/** @brief What a behaviour sees each cycle. Pointers stay valid for the call only. */
struct BehaviourInput {
  const rugbot_perception::Situation* situation = nullptr;
  const rugbot_perception::LaserScan* front_scan = nullptr;  ///< may be null
  double time = 0.0;                                          ///< [s]
  const Pose2D* pose = nullptr;      ///< odometry pose; may be null
  Pose2D laser_mount;                ///< the front laser in base_link (from tf)
  double body_half_width = 0.32;     ///< [m] flippers included: the collision guard's box
  const Trail* trail = nullptr;      ///< the way the robot came (odometry frame); may be null
  const Plan* plan = nullptr;        ///< the motion planner's latest plan; may be null
  PlanFeedback* planner = nullptr;   ///< where failed goals go; may be null
  /**
   * The collision guard's verdict on a command from the current pose (empty: no guard). A
   * behaviour that commits to a motion, such as a turn in place, asks first: the guard remembers
   * the blind side, the scan does not.
   */
  std::function<bool(const TrackCommand&)> safe;
  /** The guard's verdict from another pose (odometry frame): for a behaviour that plans motions ahead. */
  std::function<bool(const TrackCommand&, const Pose2D&)> safe_from;
  /** [m] From a pose (odometry frame) to the nearest thing the guard keeps the body off. */
  std::function<double(const Pose2D&)> clearance;
};

/**
 * @brief kRunning: the motion sequence is not finished (paper Remark 3.1); kFinished: this cycle's
 * command completes it (a stateless behaviour always finishes); kDeclined: it has nothing to do
 * now, its sequence is over without a command, and the default behaviour drives this cycle.
 */
enum class Status { kRunning, kFinished, kDeclined };

/**
 * A behaviour of the paper's Sec. III-E: an overall priority B.p, the Situation flags it handles
 * with priorities B.f_i.p, and a stateful lifecycle (start, step, halt) without threads.
 * Loaded with pluginlib; concrete behaviours override the protected hooks.
 */
class Behaviour {
 public:
  virtual ~Behaviour() = default;
  Behaviour(const Behaviour&) = delete;
  Behaviour& operator=(const Behaviour&) = delete;

  /**
   * @brief Reads `priority` and `flags/<flag name>` (B.p, B.f_i.p, both in [0, 1]) and the
   * behaviour's own parameters. Throws std::invalid_argument on a bad value.
   */
  void initialize(const std::string& name, const ParameterSource& params);

  const std::string& name() const { return name_; }
  double priority() const { return priority_; }
  /** @brief B.f_i.p; 0 for a flag the behaviour does not handle. */
  double flagPriority(rugbot_perception::Flag f) const {
    return flag_priorities_[static_cast<std::size_t>(f)];
  }
  bool handles(rugbot_perception::Flag f) const { return flagPriority(f) > 0.0; }

  /** @brief Whether another behaviour may take over while this one's sequence is unfinished. */
  virtual bool interruptible() const { return true; }
  /** @brief MotionSequenceNotFinished of Algorithm III.3. */
  bool sequenceUnfinished() const { return status_ == Status::kRunning; }

  Status start(const BehaviourInput& in, TrackCommand* cmd);
  Status step(const BehaviourInput& in, TrackCommand* cmd);
  /** @brief Interrupts an unfinished sequence. */
  void halt();

  /** @brief Non-empty when the behaviour gave up and needs the operator (cleared on start). */
  const std::string& helpRequest() const { return help_request_; }

 protected:
  Behaviour() = default;

  /** @brief Defaults before config: B.p and B.f_i.p. */
  virtual double defaultPriority() const = 0;
  virtual double defaultFlagPriority(rugbot_perception::Flag /*f*/) const { return 0.0; }
  virtual void onInitialize(const ParameterSource& /*params*/) {}
  virtual Status onStart(const BehaviourInput& in, TrackCommand* cmd) { return onRunning(in, cmd); }
  virtual Status onRunning(const BehaviourInput& in, TrackCommand* cmd) = 0;
  virtual void onHalted() {}
  void requestHelp(const std::string& why) { help_request_ = why; }

 private:
  std::string name_;
  double priority_ = 0.0;
  std::array<double, rugbot_perception::kNumFlags> flag_priorities_{};
  Status status_ = Status::kFinished;
  std::string help_request_;
};

}  // namespace rugbot_autonomy
