// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/victim_tracker.h"

#include "rugbot_victims/sight_line.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_victims {

void TrackerParams::validate() const {
  if (!(std::isfinite(merge_distance) && merge_distance > 0.0))
    throw std::invalid_argument("merge_distance must be a positive number of metres");
  if (min_detections < 1) throw std::invalid_argument("min_detections must be at least 1");
  if (!(std::isfinite(sight_depth) && sight_depth >= 0.0))
    throw std::invalid_argument("sight_depth must be a number of metres >= 0 (0: off)");
}

VictimTracker::VictimTracker(const TrackerParams& params) : params_(params) { params_.validate(); }

namespace {
/** The index of the nearest of `victims` within *best_dist of (x, y), or victims.size(); narrows *best_dist. */
std::size_t nearest(const std::vector<Victim>& victims, double x, double y, double* best_dist) {
  std::size_t best = victims.size();
  for (std::size_t i = 0; i < victims.size(); ++i) {
    const double dist = std::hypot(victims[i].x - x, victims[i].y - y);
    if (dist <= *best_dist) *best_dist = dist, best = i;
  }
  return best;
}

/**
 * The index of the victim whose line of sight `d` lies on (across within `across`, along within
 * `depth` of it, nearer or farther), the one nearest that line; victims.size() if none or if `d`
 * has no view.
 */
std::size_t onSightLine(const std::vector<Victim>& victims, const Detection& d, double across, double depth) {
  const SightLine line(d.view_x, d.view_y, d.x, d.y);
  std::size_t best = victims.size();
  if (!(depth > 0.0) || !line.valid()) return best;
  for (std::size_t i = 0; i < victims.size(); ++i) {
    const double off = line.across(victims[i].x, victims[i].y), at = line.along(victims[i].x, victims[i].y);
    if (at > 0.0 && std::abs(at - line.range()) <= depth && off <= across) across = off, best = i;
  }
  return best;
}

/** `d`'s evidence for `v`, leaving its place alone. */
void strengthen(const Detection& d, Victim* v) {
  const double confidence = std::min(std::max(d.confidence, 1e-3), 1.0);
  double& e = v->evidence[static_cast<std::size_t>(d.source)];
  e = 1.0 - (1.0 - e) * (1.0 - confidence);
  ++v->detections;
  if (!std::isnan(d.temperature) && !(v->temperature >= d.temperature)) v->temperature = d.temperature;
  v->last_seen = std::max(v->last_seen, d.time);
}

void join(const Detection& d, Victim* v, double* weight) {
  const double confidence = std::min(std::max(d.confidence, 1e-3), 1.0);
  double& w = *weight;
  v->x = (v->x * w + d.x * confidence) / (w + confidence);
  v->y = (v->y * w + d.y * confidence) / (w + confidence);
  v->z = (v->z * w + d.z * confidence) / (w + confidence);
  w += confidence;
  strengthen(d, v);
}

/** `from`'s detections (summed confidence `from_weight`) joined into `v`. */
void fold(const Victim& from, double from_weight, Victim* v, double* weight) {
  double& w = *weight;
  v->x = (v->x * w + from.x * from_weight) / (w + from_weight);
  v->y = (v->y * w + from.y * from_weight) / (w + from_weight);
  v->z = (v->z * w + from.z * from_weight) / (w + from_weight);
  w += from_weight;
  for (std::size_t s = 0; s < v->evidence.size(); ++s) v->evidence[s] = 1.0 - (1.0 - v->evidence[s]) * (1.0 - from.evidence[s]);
  v->detections += from.detections;
  if (!std::isnan(from.temperature) && !(v->temperature >= from.temperature)) v->temperature = from.temperature;
  v->first_seen = std::min(v->first_seen, from.first_seen);
  v->last_seen = std::max(v->last_seen, from.last_seen);
}
}  // namespace

std::uint32_t VictimTracker::add(const Detection& d) {
  double dist = params_.merge_distance;
  const std::size_t victim = nearest(victims_, d.x, d.y, &dist);
  const std::size_t candidate = nearest(candidates_, d.x, d.y, &dist);  // only if nearer still
  if (candidate == candidates_.size() && victim < victims_.size()) {
    join(d, &victims_[victim], &weights_[victim]);
    return victims_[victim].id;
  }
  if (candidate == candidates_.size()) {
    // Near nothing: the blob of a victim in view, placed at another depth?
    const std::size_t seen = onSightLine(victims_, d, params_.merge_distance, params_.sight_depth);
    if (seen < victims_.size()) {
      strengthen(d, &victims_[seen]);
      return victims_[seen].id;
    }
    Victim v;
    v.first_seen = d.time;
    candidates_.push_back(v);
    candidate_weights_.push_back(0.0);
  }
  const std::size_t c = candidate;  // the new one's index if there was none
  join(d, &candidates_[c], &candidate_weights_[c]);
  if (static_cast<int>(candidates_[c].detections) < params_.min_detections) return 0;
  // Its detections may have drifted to within merge_distance of a victim (a body's other end,
  // first placed farther off): then they are that victim's.
  const Victim seen = candidates_[c];
  const double weight = candidate_weights_[c];
  candidates_.erase(candidates_.begin() + static_cast<std::ptrdiff_t>(c));
  candidate_weights_.erase(candidate_weights_.begin() + static_cast<std::ptrdiff_t>(c));
  double near = params_.merge_distance;
  const std::size_t into = nearest(victims_, seen.x, seen.y, &near);
  if (into < victims_.size()) {
    fold(seen, weight, &victims_[into], &weights_[into]);
    return victims_[into].id;
  }
  victims_.push_back(seen);
  victims_.back().id = static_cast<std::uint32_t>(victims_.size());
  weights_.push_back(weight);
  return victims_.back().id;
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
