// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/situation_builder.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rugbot_perception {

void SituationParams::validate() const {
  for (std::size_t i = 0; i < kNumFlags; ++i)
    if (!(priorities[i] >= 0.0 && priorities[i] <= 1.0))
      throw std::invalid_argument(std::string("priority of ") + flagName(static_cast<Flag>(i)) +
                                  " must be in [0, 1]");
}

SituationBuilder::SituationBuilder(const SituationParams& params) : params_(params) {
  params_.validate();
}

Situation SituationBuilder::empty() const {
  Situation s;
  for (std::size_t i = 0; i < kNumFlags; ++i) s.flags[i].priority = params_.priorities[i];
  return s;
}

void SituationBuilder::applyFrontLaser(const FrontSeverities& front, Situation* situation) {
  FlagState& f = (*situation)[Flag::kObstacle];
  f[Direction::kFront] = front.front;
  f[Direction::kLeft] = front.left;
  f[Direction::kRight] = front.right;
  f.set = front.obstacle;
  f.severity = *std::max_element(f.directional.begin(), f.directional.end());
}

void SituationBuilder::applyInclinedLaser(const InclinedHazards& h, Situation* situation) {
  FlagState& o = (*situation)[Flag::kObstacle];
  o[Direction::kFront] = std::max(o[Direction::kFront], h.obstacle_front);
  o[Direction::kLeft] = std::max(o[Direction::kLeft], h.obstacle_left);
  o[Direction::kRight] = std::max(o[Direction::kRight], h.obstacle_right);
  o.set = o.set || h.obstacle;
  o.severity = *std::max_element(o.directional.begin(), o.directional.end());
  FlagState& d = (*situation)[Flag::kDitch];
  d[Direction::kFront] = h.fall_front;
  d[Direction::kLeft] = h.fall_left;
  d[Direction::kRight] = h.fall_right;
  d[Direction::kBack] = 0.0;
  d.set = h.ditch;
  d.severity = *std::max_element(d.directional.begin(), d.directional.end());
}

void SituationBuilder::applyStuck(bool stuck, Situation* situation) {
  FlagState& f = (*situation)[Flag::kStuck];
  f.set = stuck;
  f.severity = stuck ? 1.0 : 0.0;
}

void SituationBuilder::applyAttitude(const AttitudeSeverity& a, Situation* situation) {
  FlagState& f = (*situation)[Flag::kRollPitch];
  f.set = a.set;
  f.severity = a.severity;
  f[Direction::kFront] = a.front;
  f[Direction::kBack] = a.back;
  f[Direction::kLeft] = a.left;
  f[Direction::kRight] = a.right;
}

void SituationBuilder::applyStall(bool left, bool right, bool flipper, Situation* situation) {
  FlagState& f = (*situation)[Flag::kMotorsStalling];
  f.set = left || right || flipper;
  f.severity = f.set ? 1.0 : 0.0;
  f[Direction::kLeft] = left ? 1.0 : 0.0;
  f[Direction::kRight] = right ? 1.0 : 0.0;
  f[Direction::kFront] = flipper ? 1.0 : 0.0;
}

void SituationBuilder::applyVictims(const VictimFlags& v, Situation* situation) {
  auto set = [situation](Flag flag, bool on) {
    FlagState& f = (*situation)[flag];
    f.set = on;
    f.severity = on ? 1.0 : 0.0;
  };
  set(Flag::kIrDetectedVictim, v.ir);
  set(Flag::kMotionDetectorDetectedVictim, v.motion);
  set(Flag::kDetectedVictimWaitingForUser, v.waiting);
}

}  // namespace rugbot_perception
