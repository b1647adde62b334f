// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/behaviour.h"

#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::Flag;
using rugbot_perception::flagName;
using rugbot_perception::kNumFlags;

namespace {
double unitValue(const ParameterSource& params, const std::string& key, double def,
                 const std::string& name) {
  const double v = params.get(key, def);
  if (!(v >= 0.0 && v <= 1.0))
    throw std::invalid_argument(name + "/" + key + " must be in [0, 1], got " + std::to_string(v));
  return v;
}
}  // namespace

void Behaviour::initialize(const std::string& name, const ParameterSource& params) {
  name_ = name;
  priority_ = unitValue(params, "priority", defaultPriority(), name);
  for (std::size_t i = 0; i < kNumFlags; ++i) {
    const Flag f = static_cast<Flag>(i);
    flag_priorities_[i] =
        unitValue(params, std::string("flags/") + flagName(f), defaultFlagPriority(f), name);
  }
  onInitialize(params);
}

Status Behaviour::start(const BehaviourInput& in, TrackCommand* cmd) {
  help_request_.clear();
  return status_ = onStart(in, cmd);
}

Status Behaviour::step(const BehaviourInput& in, TrackCommand* cmd) {
  return status_ = onRunning(in, cmd);
}

void Behaviour::halt() {
  if (status_ == Status::kRunning) onHalted();
  status_ = Status::kFinished;
}

}  // namespace rugbot_autonomy
