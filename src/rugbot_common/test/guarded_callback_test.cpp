// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_common/guarded_callback.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <boost/function.hpp>
#include <gtest/gtest.h>
#include <ros/timer_options.h>
#include <std_msgs/String.h>

namespace rugbot_common {
namespace {

using std::chrono::seconds;

struct Recorder {
  std::vector<std::string> lines;
  ExceptionLog::Sink sink() {
    return [this](const std::string& l) { lines.push_back(l); };
  }
};

TEST(Guarded, AThrowingCallbackIsLoggedAndRunsAgainOnTheNextCall) {
  Recorder rec;
  auto log = std::make_shared<ExceptionLog>("situation: scan_front", rec.sink());
  int calls = 0;
  auto cb = guarded(log, [&calls](int beams) {
    ++calls;
    if (beams != 682) throw std::invalid_argument("expected 682 beams, got " + std::to_string(beams));
  });
  EXPECT_NO_THROW(cb(10));
  EXPECT_NO_THROW(cb(682));
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(rec.lines.size(), 1u);
  EXPECT_EQ(rec.lines[0], "situation: scan_front: expected 682 beams, got 10");
  EXPECT_EQ(log->count(), 1u);
}

TEST(Guarded, AnExceptionThatIsNotAStdExceptionIsCaughtToo) {
  Recorder rec;
  auto cb = guarded(std::make_shared<ExceptionLog>("odom", rec.sink()), [] { throw 42; });
  EXPECT_NO_THROW(cb());
  ASSERT_EQ(rec.lines.size(), 1u);
  EXPECT_EQ(rec.lines[0], "odom: an exception that is not a std::exception");
}

TEST(ExceptionLog, ReportsAtMostOncePerPeriodWithTheCountInBetween) {
  Recorder rec;
  ExceptionLog log("octomap: points", rec.sink(), seconds(5));
  const auto t0 = ExceptionLog::Clock::time_point{} + seconds(100);
  log.record("a", t0);
  log.record("b", t0 + seconds(1));
  log.record("c", t0 + seconds(4));
  log.record("d", t0 + seconds(6));
  log.record("e", t0 + seconds(7));
  ASSERT_EQ(rec.lines.size(), 2u);
  EXPECT_EQ(rec.lines[0], "octomap: points: a");
  EXPECT_EQ(rec.lines[1], "octomap: points: d (2 more since the last report)");
  EXPECT_EQ(log.count(), 5u);
}

struct Node {
  int scans = 0;
  void scanCb(const std_msgs::String::ConstPtr& m) {
    if (m->data.empty()) throw std::runtime_error("empty");
    ++scans;
  }
};

TEST(Guarded, ConvertsToTheCallbackTypesOfRoscpp) {
  // What nh.subscribe<M>() and nh.createTimer() store: boost::functions of these signatures.
  Node node;
  boost::function<void(const std_msgs::String::ConstPtr&)> sub = guarded("node: scan", &Node::scanCb, &node);
  auto msg = boost::make_shared<std_msgs::String>();
  EXPECT_NO_THROW(sub(msg));
  msg->data = "ok";
  sub(msg);
  EXPECT_EQ(node.scans, 1);

  int ticks = 0;
  ros::TimerCallback timer = guarded("node: timer", [&ticks](const ros::TimerEvent&) {
    if (++ticks == 1) throw std::runtime_error("first tick");
  });
  EXPECT_NO_THROW(timer(ros::TimerEvent()));
  timer(ros::TimerEvent());
  EXPECT_EQ(ticks, 2);
}

}  // namespace
}  // namespace rugbot_common
