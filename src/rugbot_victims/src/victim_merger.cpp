// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/victim_merger.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <boost/pending/disjoint_sets.hpp>

namespace rugbot_victims {
namespace {

/** A point to cluster: a robot's report, or a merged victim left with no report (kept in place). */
struct Node {
  const Victim* report = nullptr;           ///< null for a left merged victim
  const MergedVictim* left = nullptr;
  std::size_t robot = 0;
  std::uint32_t previous = 0;               ///< the merged id it had, 0 for none
  double x() const { return report ? report->x : left->x; }
  double y() const { return report ? report->y : left->y; }
};

}  // namespace

VictimMerger::VictimMerger(std::size_t robots, const TrackerParams& params)
    : params_(params), reports_(robots), ids_(robots) {
  params_.validate();
  if (robots == 0) throw std::invalid_argument("VictimMerger: at least one robot");
}

void VictimMerger::update(std::size_t robot, const std::vector<Victim>& victims) {
  if (robot >= reports_.size()) throw std::out_of_range("VictimMerger: no robot " + std::to_string(robot));
  // A tracker never drops a victim, so an id gone from its list means it restarted and numbers
  // from 1 again: none of its old ids names the same victim now, and a new victim 1 must not be
  // taken for the old one.
  auto& ids = ids_[robot];
  if (std::any_of(ids.begin(), ids.end(), [&](const auto& link) {
        return std::none_of(victims.begin(), victims.end(), [&](const Victim& v) { return v.id == link.first; });
      }))
    ids.clear();
  reports_[robot] = victims;
  recluster();
}

std::vector<VictimMerger::Report> VictimMerger::reportsOf(std::uint32_t id) const {
  std::vector<Report> reports;
  if (id == 0) return reports;
  for (std::size_t r = 0; r < ids_.size(); ++r)
    for (const auto& [robot_id, merged_id] : ids_[r])
      if (merged_id == id) reports.push_back(Report{r, robot_id});
  return reports;
}

void VictimMerger::recluster() {
  std::vector<Node> nodes;
  std::set<std::uint32_t> previous;  // every merged id a node had: those of reports, then of the orphans
  for (std::size_t r = 0; r < reports_.size(); ++r)
    for (const Victim& v : reports_[r]) {
      const auto it = ids_[r].find(v.id);
      Node n;
      n.report = &v;
      n.robot = r;
      n.previous = it == ids_[r].end() ? 0 : it->second;
      if (n.previous) previous.insert(n.previous);
      nodes.push_back(n);
    }
  for (const MergedVictim& m : merged_)
    if (previous.insert(m.id).second) {  // no report holds it any more
      Node n;
      n.left = &m;
      n.previous = m.id;
      nodes.push_back(n);
    }

  // Single linkage: the clusters are the connected parts of "within merge_distance".
  boost::disjoint_sets_with_storage<> sets(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j)
      if (std::hypot(nodes[i].x() - nodes[j].x(), nodes[i].y() - nodes[j].y()) <= params_.merge_distance)
        sets.union_set(i, j);
  std::vector<std::size_t> cluster_of(nodes.size());
  std::vector<std::vector<std::size_t>> clusters;  // node indices, in the order of their first node
  std::map<std::size_t, std::size_t> cluster_by_root;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto [it, added] = cluster_by_root.emplace(sets.find_set(i), clusters.size());
    if (added) clusters.emplace_back();
    clusters[it->second].push_back(i);
    cluster_of[i] = it->second;
  }

  // Ids, oldest first: each to the cluster not yet named that holds most of its nodes.
  std::vector<std::uint32_t> id_of(clusters.size(), 0);
  for (const std::uint32_t id : previous) {
    std::vector<int> count(clusters.size(), 0);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].previous == id && !id_of[cluster_of[i]]) ++count[cluster_of[i]];
    const auto most = std::max_element(count.begin(), count.end());  // the first of equals
    if (*most > 0) id_of[most - count.begin()] = id;
  }
  for (std::uint32_t& id : id_of)
    if (!id) id = next_id_++;

  std::vector<MergedVictim> merged;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    MergedVictim m;
    double x = 0.0, y = 0.0, z = 0.0;
    int count = 0, confirmed = 0, discarded = 0;
    const MergedVictim* left = nullptr;
    for (const std::size_t i : clusters[c]) {
      const Node& n = nodes[i];
      if (!n.report) {
        if (!left || n.previous == id_of[c]) left = n.left;
        continue;
      }
      x += n.report->x, y += n.report->y, z += n.report->z;
      ++count;
      confirmed += n.report->state == VictimState::kConfirmed;
      discarded += n.report->state == VictimState::kDiscarded;
      if (n.report->detections >= m.best.detections) m.best = *n.report;
      if (std::find(m.robots.begin(), m.robots.end(), n.robot) == m.robots.end()) m.robots.push_back(n.robot);
      ids_[n.robot][n.report->id] = id_of[c];
    }
    if (count == 0) {
      m = *left;  // no report left: its last place and state
    } else {
      m.x = x / count, m.y = y / count, m.z = z / count;
      std::sort(m.robots.begin(), m.robots.end());
      // One operator's yes is enough; a no only when every report says no.
      m.state = confirmed ? VictimState::kConfirmed
                : discarded == count ? VictimState::kDiscarded : VictimState::kPending;
    }
    m.id = id_of[c];
    merged.push_back(m);
  }
  std::sort(merged.begin(), merged.end(), [](const MergedVictim& a, const MergedVictim& b) { return a.id < b.id; });
  merged_ = std::move(merged);
}

}  // namespace rugbot_victims
