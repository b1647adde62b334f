// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include "rugbot_autonomy/behaviour.h"

namespace rugbot_autonomy {

/** @brief Selector parameters. */
struct SelectorParams {
  double last_repeat_priority = 0.5;  ///< LastRepeatPriority of Algorithm III.3
  void validate() const;
};

/** @brief One cycle's result, for autonomy/trace. */
struct Selection {
  Behaviour* winner = nullptr;
  std::vector<double> suitability;  ///< per behaviour, in the order given to the selector
  TrackCommand command;
};

/**
 * Picks the most suitable behaviour every cycle (paper Fig. 8, Algorithm III.3) and runs it:
 * a non-interruptible behaviour with an unfinished sequence keeps running; otherwise the
 * highest suitability wins (the first listed on a tie), and the default behaviour runs when
 * no behaviour scores above zero or the winner declines (Status::kDeclined: nothing to do now).
 * The selector does not own the behaviours.
 */
class BehaviourSelector {
 public:
  /** @param default_behaviour must be one of `behaviours` */
  BehaviourSelector(const SelectorParams& params, std::vector<Behaviour*> behaviours,
                    Behaviour* default_behaviour);

  /** @brief Algorithm III.3 for behaviour `b`, given the last active behaviour. */
  double suitability(const Behaviour& b, const rugbot_perception::Situation& s) const;

  Selection cycle(const BehaviourInput& in);
  /** @brief Halts the running behaviour (autonomy stopped, teleop took over). */
  void reset();

  const Behaviour* last() const { return last_; }

 private:
  SelectorParams params_;
  std::vector<Behaviour*> behaviours_;
  Behaviour* default_;
  Behaviour* last_ = nullptr;
};

}  // namespace rugbot_autonomy
