// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>

#include <gtest/gtest.h>

#include "rugbot_victims/victim_merger.h"

namespace rugbot_victims {
namespace {

Victim at(std::uint32_t id, double x, double y, VictimState state = VictimState::kPending, std::uint32_t detections = 1) {
  Victim v;
  v.id = id;
  v.x = x;
  v.y = y;
  v.state = state;
  v.detections = detections;
  return v;
}

TEST(VictimMerger, OneVictimSeenByTwoRobotsIsOneVictim) {
  VictimMerger m(2);
  m.update(0, {at(1, 1.0, 1.0), at(2, 4.0, 0.0)});
  m.update(1, {at(1, 1.3, 1.1), at(2, -2.0, 3.0)});
  ASSERT_EQ(m.victims().size(), 3u);
  const MergedVictim& both = m.victims()[0];
  EXPECT_EQ(both.id, 1u);
  EXPECT_EQ(both.robots, (std::vector<std::size_t>{0, 1}));
  EXPECT_NEAR(both.x, 1.15, 1e-9);
  EXPECT_NEAR(both.y, 1.05, 1e-9);
  EXPECT_EQ(m.victims()[1].robots, std::vector<std::size_t>{0});
  EXPECT_EQ(m.victims()[2].robots, std::vector<std::size_t>{1});
  EXPECT_EQ(m.victims()[2].id, 3u);
}

TEST(VictimMerger, TheOperatorsAnswerAboutAMergedVictimGoesToEveryReportBehindIt) {
  VictimMerger m(2);
  m.update(0, {at(1, 1.0, 1.0), at(2, 4.0, 0.0)});
  m.update(1, {at(1, -2.0, 3.0), at(2, 1.2, 1.0)});
  const auto both = m.reportsOf(1);  // robot 0's victim 1 and robot 1's victim 2
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].robot, 0u);
  EXPECT_EQ(both[0].id, 1u);
  EXPECT_EQ(both[1].robot, 1u);
  EXPECT_EQ(both[1].id, 2u);
  const auto one = m.reportsOf(3);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].robot, 1u);
  EXPECT_EQ(one[0].id, 1u);
  EXPECT_TRUE(m.reportsOf(0).empty());
  EXPECT_TRUE(m.reportsOf(4).empty());
  // A restarted tracker's old victims are no longer behind their merged ones.
  m.update(1, {at(1, 9.0, 9.0)});
  EXPECT_EQ(m.reportsOf(1).size(), 1u);
  EXPECT_TRUE(m.reportsOf(3).empty());
}

TEST(VictimMerger, OneRobotsTwoReportsOfOneVictimAreOne) {
  // Its map drifted: seen again from elsewhere, its tracker made a second victim 0.45 m from the
  // first. The operator wants one marker.
  VictimMerger m(2);
  m.update(0, {at(1, 0.0, 0.0)});
  m.update(0, {at(1, 0.0, 0.0), at(2, 0.45, 0.0)});
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_EQ(m.victims()[0].robots, std::vector<std::size_t>{0}) << "robot 0 once";
  EXPECT_NEAR(m.victims()[0].x, 0.225, 1e-9);
  // The other robot's report of it joins too.
  m.update(1, {at(7, 0.3, 0.05)});
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_EQ(m.victims()[0].robots, (std::vector<std::size_t>{0, 1}));
}

TEST(VictimMerger, ARestartedTrackersNewVictimOneIsNotItsOldOne) {
  VictimMerger m(2);
  m.update(0, {at(1, 0.0, 0.0, VictimState::kConfirmed), at(2, 3.0, 0.0)});
  m.update(1, {at(1, 0.1, 0.0)});
  // Robot 0's tracker restarts and finds, as its new victim 1, a victim far from its old one.
  m.update(0, {at(1, 6.0, 2.0)});
  ASSERT_EQ(m.victims().size(), 3u);
  EXPECT_NEAR(m.victims()[0].x, 0.1, 1e-9) << "the old victim 1 keeps robot 1's report only";
  EXPECT_EQ(m.victims()[0].state, VictimState::kPending) << "its confirmation went with the old list";
  EXPECT_NEAR(m.victims()[1].x, 3.0, 1e-9) << "a victim no list holds keeps its last place";
  EXPECT_EQ(m.victims()[2].id, 3u);
  EXPECT_NEAR(m.victims()[2].x, 6.0, 1e-9);
  // Seen again at the old place, its new victim 2 joins the old merged victim 1.
  m.update(0, {at(1, 6.0, 2.0), at(2, 0.05, 0.0)});
  ASSERT_EQ(m.victims().size(), 3u);
  EXPECT_NEAR(m.victims()[0].x, 0.075, 1e-9);
}

TEST(VictimMerger, IdsAreStableAsReportsMoveAndStatesFollowTheOperators) {
  VictimMerger m(2);
  m.update(0, {at(1, 2.0, 2.0)});
  m.update(1, {at(4, 2.3, 2.0)});
  ASSERT_EQ(m.victims().size(), 1u);
  // Robot 0's estimate moves 0.4 m: still within merge_distance of robot 1's, still victim 1.
  m.update(0, {at(1, 2.7, 2.0, VictimState::kConfirmed, 5)});
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_EQ(m.victims()[0].id, 1u);
  EXPECT_EQ(m.victims()[0].state, VictimState::kConfirmed) << "one operator's yes is enough";
  EXPECT_EQ(m.victims()[0].best.detections, 5u);
  // Both discard: discarded. Only one discards: still pending.
  m.update(0, {at(1, 2.7, 2.0, VictimState::kDiscarded)});
  EXPECT_EQ(m.victims()[0].state, VictimState::kPending);
  m.update(1, {at(4, 2.3, 2.0, VictimState::kDiscarded)});
  EXPECT_EQ(m.victims()[0].state, VictimState::kDiscarded);
  // A robot's list empties (its tracker restarted): the merged victim keeps its place.
  m.update(0, {});
  EXPECT_NEAR(m.victims()[0].x, 2.3, 1e-9) << "where the robot still reporting it puts it";
  m.update(1, {});
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_NEAR(m.victims()[0].x, 2.3, 1e-9);
  EXPECT_TRUE(m.reportsOf(1).empty()) << "no tracker holds it now";
}

TEST(VictimMerger, ReportsThatMoveApartSplitAndTheOldIdStaysWithTheFirst) {
  VictimMerger m(2);
  m.update(0, {at(1, 2.0, 2.0)});
  m.update(1, {at(4, 2.3, 2.0)});
  m.update(0, {at(1, 2.9, 2.0)});  // 0.6 m from robot 1's: two places now
  ASSERT_EQ(m.victims().size(), 2u);
  EXPECT_EQ(m.victims()[0].id, 1u);
  EXPECT_EQ(m.victims()[0].robots, std::vector<std::size_t>{0});
  EXPECT_EQ(m.victims()[1].id, 2u);
  EXPECT_EQ(m.victims()[1].robots, std::vector<std::size_t>{1});
  // Back together, the older id names them again and the other goes.
  m.update(0, {at(1, 2.5, 2.0)});
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_EQ(m.victims()[0].id, 1u);
  EXPECT_EQ(m.reportsOf(1).size(), 2u);
  EXPECT_TRUE(m.reportsOf(2).empty());
}

TEST(VictimMerger, TheMergedListDependsOnTheListsNotOnTheOrderTheirReportsCameIn) {
  // A team mission's case: robot 1 reported a phantom near victim 5, robot 0's report of victim 5
  // came near the phantom, the phantom's estimate moved beyond the wall, and then robot 1 reported
  // victim 5 itself near robot 0's report. Joined to the nearest merged victim as each came, robot
  // 0's report stayed with the phantom and robot 1's made victim 5 a second time.
  VictimMerger late(2);
  late.update(1, {at(1, 0.50, 2.90)});
  late.update(0, {at(1, 0.66, 2.59)});
  ASSERT_EQ(late.victims().size(), 1u) << "0.35 m apart: one so far";
  late.update(1, {at(1, 0.37, 3.03), at(2, 0.96, 2.42)});
  // All at once, in either order, the same two: victim 5 from both robots, and the phantom.
  VictimMerger at_once(2), reversed(2);
  at_once.update(0, {at(1, 0.66, 2.59)});
  at_once.update(1, {at(1, 0.37, 3.03), at(2, 0.96, 2.42)});
  reversed.update(1, {at(1, 0.37, 3.03), at(2, 0.96, 2.42)});
  reversed.update(0, {at(1, 0.66, 2.59)});
  for (const VictimMerger* m : {&late, &at_once, &reversed}) {
    ASSERT_EQ(m->victims().size(), 2u);
    const auto five = std::find_if(m->victims().begin(), m->victims().end(),
                                   [](const MergedVictim& v) { return v.robots.size() == 2; });
    ASSERT_NE(five, m->victims().end()) << "victim 5 from both robots";
    EXPECT_NEAR(five->x, 0.81, 1e-9);
    EXPECT_NEAR(five->y, 2.505, 1e-9);
    const auto phantom = five == m->victims().begin() ? m->victims().end() - 1 : m->victims().begin();
    EXPECT_EQ(phantom->robots, std::vector<std::size_t>{1});
    EXPECT_NEAR(phantom->y, 3.03, 1e-9);
  }
  EXPECT_EQ(late.victims()[0].id, 1u) << "victim 5 keeps the id robot 0's report had";
  EXPECT_EQ(late.victims()[0].robots.size(), 2u);
  EXPECT_EQ(late.victims()[1].id, 2u);
}

TEST(VictimMerger, AGoneIdIsNotReused) {
  VictimMerger m(2);
  m.update(0, {at(1, 0.0, 0.0)});
  m.update(1, {at(1, 0.8, 0.0)});
  ASSERT_EQ(m.victims().size(), 2u);
  m.update(1, {at(1, 0.4, 0.0)});  // the same victim after all
  ASSERT_EQ(m.victims().size(), 1u);
  EXPECT_EQ(m.victims()[0].id, 1u);
  m.update(1, {at(1, 0.4, 0.0), at(2, 5.0, 0.0)});
  ASSERT_EQ(m.victims().size(), 2u);
  EXPECT_EQ(m.victims()[1].id, 3u) << "2 named another victim on the operator's screen";
}

TEST(VictimMerger, FarApartReportsStaySeparateAndBadInputIsRefused) {
  VictimMerger m(2);
  m.update(0, {at(1, 0.0, 0.0)});
  m.update(1, {at(1, 0.51, 0.0)});
  EXPECT_EQ(m.victims().size(), 2u) << "beyond merge_distance 0.5 m";
  EXPECT_THROW(m.update(2, {}), std::out_of_range);
  EXPECT_THROW(VictimMerger(0), std::invalid_argument);
  TrackerParams bad;
  bad.merge_distance = -1.0;
  EXPECT_THROW(VictimMerger(2, bad), std::invalid_argument);
}

}  // namespace
}  // namespace rugbot_victims
