// SPDX-License-Identifier: BSD-3-Clause
// Algorithm III.3 on hand-computed cases, and the interruption rules.
#include "rugbot_autonomy/behaviour_selector.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "test_behaviours.h"

using namespace rugbot_autonomy;
using rugbot_autonomy::testing::CountingBehaviour;
using rugbot_perception::Flag;
using rugbot_perception::Situation;

namespace {
Situation situationWith(std::initializer_list<std::pair<Flag, double>> set) {
  Situation s;
  for (auto [flag, priority] : set) {
    s[flag].set = true;
    s[flag].priority = priority;
  }
  return s;
}
void init(Behaviour* b, const char* name) { b->initialize(name, MapParameterSource{}); }
}  // namespace

TEST(BehaviourSelector, SuitabilityIsTheSumOverSharedFlags) {
  CountingBehaviour a(0.8, Flag::kStuck, 0.5, 1);
  init(&a, "a");
  BehaviourSelector sel({0.5}, {&a}, &a);
  // 0.8 * 0.5 * 0.9 = 0.36; the unset Ditch flag and the unhandled Obstacle add nothing.
  const Situation s = situationWith({{Flag::kStuck, 0.9}, {Flag::kObstacle, 1.0}});
  EXPECT_DOUBLE_EQ(sel.suitability(a, s), 0.36);
  EXPECT_DOUBLE_EQ(sel.suitability(a, situationWith({})), 0.0);
}

TEST(BehaviourSelector, FlagPrioritiesComeFromConfig) {
  CountingBehaviour a(0.8, Flag::kStuck, 0.5, 1);
  a.initialize("a", MapParameterSource({{"priority", 0.4}, {"flags/ditch", 1.0}}));
  BehaviourSelector sel({0.5}, {&a}, &a);
  // (0.4 * 0.5 * 0.9) + (0.4 * 1.0 * 0.5)
  EXPECT_DOUBLE_EQ(sel.suitability(a, situationWith({{Flag::kStuck, 0.9}, {Flag::kDitch, 0.5}})),
                   0.18 + 0.2);
  EXPECT_THROW(a.initialize("a", MapParameterSource({{"priority", 1.5}})), std::invalid_argument);
}

TEST(BehaviourSelector, HighestWinsAndDefaultWhenNothingScores) {
  CountingBehaviour def(0.5, Flag::kObstacle, 1.0, 1), backoff(0.9, Flag::kStuck, 1.0, 1);
  init(&def, "default");
  init(&backoff, "backoff");
  BehaviourSelector sel({0.5}, {&def, &backoff}, &def);
  BehaviourInput in;
  Situation none = situationWith({});
  in.situation = &none;
  EXPECT_EQ(sel.cycle(in).winner, &def);
  Situation stuck = situationWith({{Flag::kStuck, 0.8}, {Flag::kObstacle, 0.5}});
  in.situation = &stuck;
  const Selection s = sel.cycle(in);
  EXPECT_EQ(s.winner, &backoff);  // 0.72 against 0.25
  ASSERT_EQ(s.suitability.size(), 2u);
  EXPECT_DOUBLE_EQ(s.suitability[0], 0.25);
  EXPECT_DOUBLE_EQ(s.suitability[1], 0.72);
  EXPECT_DOUBLE_EQ(s.command.left, 0.9);
}

TEST(BehaviourSelector, LastRepeatPriorityKeepsAnUnfinishedSequence) {
  CountingBehaviour a(0.5, Flag::kStuck, 1.0, 3), b(0.6, Flag::kObstacle, 1.0, 1);
  init(&a, "a");
  init(&b, "b");
  BehaviourSelector sel({0.3}, {&a, &b}, &b);
  Situation stuck = situationWith({{Flag::kStuck, 1.0}});
  BehaviourInput in;
  in.situation = &stuck;
  EXPECT_EQ(sel.cycle(in).winner, &a);  // a: 0.5
  // Now both flags: a 0.5 + LastRepeatPriority 0.3 = 0.8 beats b's 0.6.
  Situation both = situationWith({{Flag::kStuck, 1.0}, {Flag::kObstacle, 1.0}});
  in.situation = &both;
  const Selection s = sel.cycle(in);
  EXPECT_EQ(s.winner, &a);
  EXPECT_DOUBLE_EQ(s.suitability[0], 0.8);
  EXPECT_EQ(a.starts, 1);
  EXPECT_EQ(a.runs, 2);
  // a's last step finishes the sequence; with no repeat bonus b wins, and a is not halted.
  sel.cycle(in);
  EXPECT_EQ(sel.cycle(in).winner, &b);
  EXPECT_EQ(a.halts, 0);
}

TEST(BehaviourSelector, InterruptionHaltsTheLoserAndNonInterruptibleKeepsRunning) {
  CountingBehaviour victim(1.0, Flag::kIrDetectedVictim, 1.0, 5, /*interruptible=*/false);
  CountingBehaviour backoff(0.6, Flag::kStuck, 1.0, 5);
  CountingBehaviour def(0.1, Flag::kObstacle, 1.0, 1);
  init(&victim, "victim");
  init(&backoff, "backoff");
  init(&def, "default");
  BehaviourSelector sel({0.0}, {&victim, &backoff, &def}, &def);
  BehaviourInput in;
  Situation stuck = situationWith({{Flag::kStuck, 1.0}});
  in.situation = &stuck;
  EXPECT_EQ(sel.cycle(in).winner, &backoff);
  Situation v = situationWith({{Flag::kIrDetectedVictim, 1.0}});
  in.situation = &v;
  EXPECT_EQ(sel.cycle(in).winner, &victim);  // interrupts the interruptible back off
  EXPECT_EQ(backoff.halts, 1);
  // Victim Found cannot be interrupted while unfinished, even when its flag clears.
  in.situation = &stuck;
  EXPECT_EQ(sel.cycle(in).winner, &victim);
  EXPECT_EQ(victim.halts, 0);
  sel.reset();
  EXPECT_EQ(victim.halts, 1);
}

TEST(BehaviourSelector, ADecliningWinnerLeavesTheCycleToTheDefault) {
  CountingBehaviour planner(1.0, Flag::kPlannerTimer, 1.0, 2), def(0.5, Flag::kObstacle, 1.0, 1);
  planner.decline = true;
  init(&planner, "planner");
  init(&def, "default");
  BehaviourSelector sel({0.5}, {&planner, &def}, &def);
  Situation s = situationWith({{Flag::kPlannerTimer, 0.3}, {Flag::kObstacle, 0.5}});
  BehaviourInput in;
  in.situation = &s;
  Selection first = sel.cycle(in);  // planner 0.3 beats default 0.25 and starts its 2 steps
  EXPECT_EQ(first.winner, &planner);
  EXPECT_DOUBLE_EQ(first.command.left, 1.0);
  // Its second step ends the sequence without a command: the default drives this same cycle.
  Selection second = sel.cycle(in);
  EXPECT_EQ(second.winner, &def);
  EXPECT_DOUBLE_EQ(second.command.left, 0.5);
  EXPECT_EQ(planner.runs, 2);
  EXPECT_EQ(def.starts, 1);
  EXPECT_EQ(sel.last(), &def);
  // A finishing (not declining) behaviour keeps its command: stateless ones always finish.
  planner.decline = false;
  EXPECT_EQ(sel.cycle(in).winner, &planner);
  EXPECT_EQ(sel.cycle(in).winner, &planner);
  EXPECT_EQ(sel.last(), &planner);
}

TEST(BehaviourSelector, DefaultMustBeListed) {
  CountingBehaviour a(0.5, Flag::kStuck, 1.0, 1), b(0.5, Flag::kStuck, 1.0, 1);
  EXPECT_THROW(BehaviourSelector({0.5}, {&a}, &b), std::invalid_argument);
}
