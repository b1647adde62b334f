// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/victim_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_victims {

void TrackerParams::validate() const {
  if (!(std::isfinite(merge_distance) && merge_distance > 0.0))
    throw std::invalid_argument("merge_distance must be a positive number of metres");
}

VictimTracker::VictimTracker(const TrackerParams& params) : params_(params) { params_.validate(); }

std::uint32_t VictimTracker::add(const Detection& d) {
  const double confidence = std::min(std::max(d.confidence, 1e-3), 1.0);
  std::size_t best = victims_.size();
  double best_dist = params_.merge_distance;
  for (std::size_t i = 0; i < victims_.size(); ++i) {
    const double dist = std::hypot(victims_[i].x - d.x, victims_[i].y - d.y);
    if (dist <= best_dist) {
      best_dist = dist;
      best = i;
    }
  }
  if (best == victims_.size()) {
    Victim v;
    v.id = static_cast<std::uint32_t>(victims_.size() + 1);
    v.first_seen = d.time;
    victims_.push_back(v);
    weights_.push_back(0.0);
  }
  Victim& v = victims_[best];
  double& w = weights_[best];
  v.x = (v.x * w + d.x * confidence) / (w + confidence);
  v.y = (v.y * w + d.y * confidence) / (w + confidence);
  v.z = (v.z * w + d.z * confidence) / (w + confidence);
  w += confidence;
  double& e = v.evidence[static_cast<std::size_t>(d.source)];
  e = 1.0 - (1.0 - e) * (1.0 - confidence);
  ++v.detections;
  if (!std::isnan(d.temperature) && !(v.temperature >= d.temperature)) v.temperature = d.temperature;
  v.last_seen = std::max(v.last_seen, d.time);
  return v.id;
}

std::size_t VictimTracker::support(Source source, double x, double y, double radius, double confidence, double time) {
  const double c = std::min(std::max(confidence, 0.0), 1.0);
  std::size_t n = 0;
  for (Victim& v : victims_) {
    if (std::hypot(v.x - x, v.y - y) > radius) continue;
    double& e = v.evidence[static_cast<std::size_t>(source)];
    e = 1.0 - (1.0 - e) * (1.0 - c);
    v.last_seen = std::max(v.last_seen, time);
    ++n;
  }
  return n;
}

bool VictimTracker::confirm(std::uint32_t id, bool accept) {
  if (id == 0 || id > victims_.size()) return false;
  victims_[id - 1].state = accept ? VictimState::kConfirmed : VictimState::kDiscarded;
  return true;
}

const Victim* VictimTracker::find(std::uint32_t id) const {
  return id == 0 || id > victims_.size() ? nullptr : &victims_[id - 1];
}

}  // namespace rugbot_victims
