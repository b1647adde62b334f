// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_operator/screenshot_request.h"

#include <gtest/gtest.h>

using rugbot_operator::DisplayState;
using rugbot_operator::ScreenshotRequest;
using Step = ScreenshotRequest::Step;

TEST(ScreenshotRequest, WaitsForAllEnabledDisplaysThenSettles) {
  ScreenshotRequest r({}, /*deadline=*/10.0, /*settle_frames=*/3);
  std::vector<DisplayState> d = {{"RobotModel", true, false, "URDF (loading)"},
                                 {"Off", false, false, "ignored"}};
  EXPECT_EQ(r.update(d, 1, 0.0), Step::kWaiting);
  d[0].ok = true;
  EXPECT_EQ(r.update(d, 2, 1.0), Step::kWaiting);  // ready at frame 2
  EXPECT_EQ(r.update(d, 4, 1.1), Step::kWaiting);
  EXPECT_EQ(r.update(d, 5, 1.2), Step::kCapture);  // 3 frames later
}

TEST(ScreenshotRequest, WaitsOnlyForNamedDisplays) {
  ScreenshotRequest r({"RobotModel"}, 10.0, 0);
  std::vector<DisplayState> d = {{"RobotModel", true, true, ""}, {"Map", true, false, "no map"}};
  EXPECT_EQ(r.update(d, 7, 0.0), Step::kCapture);
}

TEST(ScreenshotRequest, TimesOutNamingTheDisplays) {
  ScreenshotRequest r({"Scan", "Missing"}, 5.0, 1);
  std::vector<DisplayState> d = {{"Scan", true, false, "Topic (No messages received)"}};
  EXPECT_EQ(r.update(d, 1, 4.0), Step::kWaiting);
  EXPECT_EQ(r.update(d, 2, 5.0), Step::kTimedOut);
  EXPECT_EQ(r.failure(),
            "displays not ready: Missing: no such display; Scan: Topic (No messages received)");
}

TEST(ScreenshotRequest, RestartsSettlingWhenADisplayFallsBack) {
  ScreenshotRequest r({}, 10.0, 2);
  std::vector<DisplayState> d = {{"Scan", true, true, ""}};
  EXPECT_EQ(r.update(d, 1, 0.0), Step::kWaiting);
  d[0].ok = false;
  EXPECT_EQ(r.update(d, 2, 0.1), Step::kWaiting);
  d[0].ok = true;
  EXPECT_EQ(r.update(d, 3, 0.2), Step::kWaiting);  // settling restarts at frame 3
  EXPECT_EQ(r.update(d, 4, 0.3), Step::kWaiting);
  EXPECT_EQ(r.update(d, 5, 0.4), Step::kCapture);
}

TEST(ScreenshotRequest, DisplaysWithATopicNeedAMessage) {
  ScreenshotRequest r({"Scan"}, 5.0, 0);
  DisplayState scan{"Scan", true, true, ""};
  scan.topic = "/scan_front";
  EXPECT_EQ(r.update({scan}, 1, 1.0), Step::kWaiting);
  EXPECT_EQ(r.update({scan}, 2, 5.0), Step::kTimedOut);
  EXPECT_EQ(r.failure(), "displays not ready: Scan: no message on /scan_front");
  ScreenshotRequest again({"Scan"}, 5.0, 0);
  scan.received = true;
  EXPECT_EQ(again.update({scan}, 3, 1.0), Step::kCapture);
}
