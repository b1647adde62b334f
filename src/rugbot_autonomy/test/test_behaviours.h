// SPDX-License-Identifier: BSD-3-Clause
// Deterministic behaviours for selector tests (BT.CPP's action_test_node.h idea).
#pragma once

#include "rugbot_autonomy/behaviour.h"

namespace rugbot_autonomy {
namespace testing {

/** Handles one flag; runs `steps` cycles before its sequence finishes; counts its lifecycle. */
class CountingBehaviour : public Behaviour {
 public:
  CountingBehaviour(double priority, rugbot_perception::Flag flag, double flag_priority, int steps,
                    bool interruptible = true)
      : p_(priority), flag_(flag), fp_(flag_priority), steps_(steps), interruptible_(interruptible) {}
  bool decline = false;  ///< end sequences with Status::kDeclined instead of kFinished
  bool interruptible() const override { return interruptible_; }
  int starts = 0, runs = 0, halts = 0;

 protected:
  double defaultPriority() const override { return p_; }
  double defaultFlagPriority(rugbot_perception::Flag f) const override { return f == flag_ ? fp_ : 0.0; }
  Status onStart(const BehaviourInput& in, TrackCommand* cmd) override {
    ++starts;
    left_ = steps_;
    return onRunning(in, cmd);
  }
  Status onRunning(const BehaviourInput&, TrackCommand* cmd) override {
    ++runs;
    cmd->left = p_;
    if (--left_ > 0) return Status::kRunning;
    return decline ? Status::kDeclined : Status::kFinished;
  }
  void onHalted() override { ++halts; }

 private:
  double p_;
  rugbot_perception::Flag flag_;
  double fp_;
  int steps_;
  bool interruptible_;
  int left_ = 0;
};

}  // namespace testing
}  // namespace rugbot_autonomy
