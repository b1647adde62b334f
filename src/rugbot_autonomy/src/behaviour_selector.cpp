// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/behaviour_selector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::kNumFlags;
using rugbot_perception::Situation;

void SelectorParams::validate() const {
  if (!(std::isfinite(last_repeat_priority) && last_repeat_priority >= 0.0))
    throw std::invalid_argument("last_repeat_priority must be >= 0");
}

BehaviourSelector::BehaviourSelector(const SelectorParams& params, std::vector<Behaviour*> behaviours,
                                     Behaviour* default_behaviour)
    : params_(params), behaviours_(std::move(behaviours)), default_(default_behaviour) {
  params_.validate();
  if (std::find(behaviours_.begin(), behaviours_.end(), default_) == behaviours_.end())
    throw std::invalid_argument("the default behaviour must be one of the behaviours");
}

double BehaviourSelector::suitability(const Behaviour& b, const Situation& s) const {
  double score = 0.0;
  for (std::size_t i = 0; i < kNumFlags; ++i) {
    const auto f = static_cast<rugbot_perception::Flag>(i);
    if (s[f].set && b.handles(f)) score += b.priority() * b.flagPriority(f) * s[f].priority;
  }
  if (&b == last_ && b.sequenceUnfinished()) score += params_.last_repeat_priority;
  return score;
}

Selection BehaviourSelector::cycle(const BehaviourInput& in) {
  Selection sel;
  sel.suitability.reserve(behaviours_.size());
  double best = 0.0;
  for (Behaviour* b : behaviours_) {
    const double score = suitability(*b, *in.situation);
    sel.suitability.push_back(score);
    if (score > best) {
      best = score;
      sel.winner = b;
    }
  }
  if (last_ && last_->sequenceUnfinished() && !last_->interruptible()) sel.winner = last_;
  if (!sel.winner) sel.winner = default_;

  auto run = [&](Behaviour* b) {
    if (b == last_) return b->step(in, &sel.command);
    if (last_) last_->halt();
    last_ = b;
    return b->start(in, &sel.command);
  };
  // A behaviour with nothing to do (no plan, its sequence just ended) leaves this cycle's command
  // to the default one, so the robot never gets a stray zero.
  if (run(sel.winner) == Status::kDeclined && sel.winner != default_) {
    sel.command = TrackCommand{};
    sel.winner = default_;
    run(default_);
  }
  return sel;
}

void BehaviourSelector::reset() {
  if (last_) last_->halt();
  last_ = nullptr;
}

}  // namespace rugbot_autonomy
