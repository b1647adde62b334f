// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_operator/screenshot_request.h"

#include <algorithm>
#include <utility>

namespace rugbot_operator {

ScreenshotRequest::ScreenshotRequest(std::vector<std::string> wait_for, double deadline,
                                     int settle_frames)
    : wait_for_(std::move(wait_for)), deadline_(deadline), settle_frames_(settle_frames) {}

ScreenshotRequest::Step ScreenshotRequest::update(const std::vector<DisplayState>& displays,
                                                  uint64_t frame, double now) {
  std::string missing;
  for (const std::string& name : wait_for_) {
    const bool known = std::any_of(displays.begin(), displays.end(),
                                   [&](const DisplayState& d) { return d.name == name; });
    if (!known) missing += (missing.empty() ? "" : "; ") + name + ": no such display";
  }
  for (const DisplayState& d : displays) {
    const bool awaited =
        wait_for_.empty() ? d.enabled
                          : std::find(wait_for_.begin(), wait_for_.end(), d.name) != wait_for_.end();
    if (!awaited) continue;
    if (!d.enabled)
      missing += (missing.empty() ? "" : "; ") + d.name + ": disabled";
    else if (!d.ok)
      missing += (missing.empty() ? "" : "; ") + d.name + ": " + d.status_text;
    else if (!d.topic.empty() && !d.received)
      missing += (missing.empty() ? "" : "; ") + d.name + ": no message on " + d.topic;
  }

  if (!missing.empty()) {
    // A display can fall back (a topic stalls): start settling again once it recovers.
    ready_ = false;
    if (now >= deadline_) {
      failure_ = "displays not ready: " + missing;
      return Step::kTimedOut;
    }
    return Step::kWaiting;
  }
  if (!ready_) {
    ready_ = true;
    ready_frame_ = frame;
  }
  if (frame >= ready_frame_ + static_cast<uint64_t>(settle_frames_)) return Step::kCapture;
  if (now >= deadline_ + 5.0) {  // rendering itself stalled
    failure_ = "rviz rendered no frames after its displays became ready";
    return Step::kTimedOut;
  }
  return Step::kWaiting;
}

}  // namespace rugbot_operator
