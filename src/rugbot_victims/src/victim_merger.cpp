// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/victim_merger.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rugbot_victims {

VictimMerger::VictimMerger(std::size_t robots, const TrackerParams& params)
    : params_(params), reports_(robots), links_(robots) {
  params_.validate();
  if (robots == 0) throw std::invalid_argument("VictimMerger: at least one robot");
}

void VictimMerger::update(std::size_t robot, const std::vector<Victim>& victims) {
  if (robot >= reports_.size()) throw std::out_of_range("VictimMerger: no robot " + std::to_string(robot));
  reports_[robot] = victims;
  auto& links = links_[robot];
  // A tracker never drops a victim, so an id gone from its list means it restarted and numbers
  // from 1 again: none of its old ids names the same victim now (their merged victims keep their
  // last places), and a new victim 1 must not be taken for the old one.
  if (std::any_of(links.begin(), links.end(), [&](const Link& l) {
        return std::none_of(victims.begin(), victims.end(), [&](const Victim& v) { return v.id == l.robot_id; });
      }))
    links.clear();
  for (const Victim& v : victims) {
    if (std::any_of(links.begin(), links.end(), [&](const Link& l) { return l.robot_id == v.id; })) continue;
    // A new victim of this robot: the nearest merged one. Its own tracker made it apart from its
    // other victims, but its map drifts: seen again from elsewhere, one victim can become two.
    std::size_t best = merged_.size();
    double best_d = params_.merge_distance;
    for (std::size_t m = 0; m < merged_.size(); ++m) {
      const double d = std::hypot(merged_[m].x - v.x, merged_[m].y - v.y);
      if (d <= best_d) best_d = d, best = m;
    }
    if (best == merged_.size()) {
      MergedVictim m;
      m.id = static_cast<std::uint32_t>(merged_.size() + 1);
      m.x = v.x, m.y = v.y, m.z = v.z;
      merged_.push_back(m);
    }
    auto& in = merged_[best].robots;
    if (std::find(in.begin(), in.end(), robot) == in.end()) in.push_back(robot);
    links.push_back(Link{v.id, best});
  }
  rebuild();
}

std::vector<VictimMerger::Report> VictimMerger::reportsOf(std::uint32_t id) const {
  std::vector<Report> reports;
  if (id == 0 || id > merged_.size()) return reports;
  for (std::size_t r = 0; r < links_.size(); ++r)
    for (const Link& l : links_[r])
      if (l.merged == id - 1) reports.push_back(Report{r, l.robot_id});
  return reports;
}

void VictimMerger::rebuild() {
  // Positions, states and the best report follow the robots' latest lists; a merged victim whose
  // reports all left their lists (a restarted tracker) keeps its last place.
  struct Sum {
    double x = 0.0, y = 0.0, z = 0.0;
    int count = 0, confirmed = 0, discarded = 0;
    Victim best;
  };
  std::vector<Sum> sums(merged_.size());
  for (std::size_t r = 0; r < reports_.size(); ++r)
    for (const Link& l : links_[r]) {
      const auto it = std::find_if(reports_[r].begin(), reports_[r].end(), [&](const Victim& v) { return v.id == l.robot_id; });
      if (it == reports_[r].end()) continue;
      Sum& s = sums[l.merged];
      s.x += it->x, s.y += it->y, s.z += it->z;
      ++s.count;
      s.confirmed += it->state == VictimState::kConfirmed;
      s.discarded += it->state == VictimState::kDiscarded;
      if (it->detections >= s.best.detections) s.best = *it;
    }
  for (std::size_t i = 0; i < merged_.size(); ++i) {
    const Sum& s = sums[i];
    if (s.count == 0) continue;
    MergedVictim& m = merged_[i];
    m.x = s.x / s.count, m.y = s.y / s.count, m.z = s.z / s.count;
    m.best = s.best;
    // One operator's yes is enough; a no only when every report says no.
    m.state = s.confirmed ? VictimState::kConfirmed
              : s.discarded == s.count ? VictimState::kDiscarded : VictimState::kPending;
  }
}

}  // namespace rugbot_victims
