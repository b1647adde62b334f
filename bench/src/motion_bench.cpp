// SPDX-License-Identifier: BSD-3-Clause
// Issue 9's target: the motion detector on 640 x 480 frames at least 5x faster than OpenCV's MOG2
// background subtractor on the same frames, with equal detections on the test sequences, and
// under 1.5 ms a frame. Two seeded sequences like the gtests': a victim waving in a textured
// scene with camera noise, and the same scene still (with a light step half-way for ours).
#include <chrono>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "rugbot_victims/motion_detector.h"

using Clock = std::chrono::steady_clock;
using rugbot_victims::MotionDetector;
using rugbot_victims::MotionParams;

namespace {

enum class Kind { kWaving, kStill, kLightStep };

std::vector<cv::Mat> sequence(Kind kind, int frames) {
  cv::RNG rng(7);
  cv::Mat background(480, 640, CV_8UC3);
  rng.fill(background, cv::RNG::UNIFORM, cv::Scalar::all(40), cv::Scalar::all(160));
  cv::GaussianBlur(background, background, cv::Size(7, 7), 2.0);
  std::vector<cv::Mat> out;
  for (int i = 0; i < frames; ++i) {
    cv::Mat f = background.clone();
    const int x = 320 + (kind == Kind::kWaving && i >= 10 ? (i % 2 ? -8 : 8) : 8);
    cv::ellipse(f, cv::Point(x, 240), cv::Size(64, 40), 0, 0, 360, cv::Scalar(110, 140, 190), cv::FILLED);
    const double gain = kind == Kind::kLightStep && i >= frames / 2 ? 1.3 : 1.0;
    cv::Mat noise(f.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
    cv::Mat g;
    f.convertTo(g, CV_16SC3, gain);
    g += noise;
    g.convertTo(f, CV_8UC3);
    out.push_back(f);
  }
  return out;
}

/** The foreground regions (shadows, 127, left out) of at least 0.2 % of the image, together, as ours. */
bool mogRegion(const cv::Mat& fg, cv::Point2d* centroid) {
  cv::Mat m, labels, stats, centroids;
  cv::threshold(fg, m, 200, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
  double area = 0.0;
  cv::Point2d sum;
  for (int i = 1; i < n; ++i) {
    const int a = stats.at<int>(i, cv::CC_STAT_AREA);
    if (a < 0.002 * fg.total()) continue;
    sum += a * cv::Point2d(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    area += a;
  }
  if (area > 0) *centroid = sum / area;
  return area > 0;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

/** A verdict: was a victim found, and where. */
struct Verdict {
  bool found = false;
  cv::Point2d where;
};

}  // namespace

int main() {
  constexpr int kFrames = 200, kLearn = 10;
  cv::setNumThreads(1);  // one core each: the robot's other nodelets need the other
  double ours_ms = 0.0, mog_ms = 0.0;
  int timed = 0;
  bool equal = true;
  const char* names[] = {"waving", "still", "light step"};
  for (Kind kind : {Kind::kWaving, Kind::kStill, Kind::kLightStep}) {
    const std::vector<cv::Mat> frames = sequence(kind, kFrames);
    MotionDetector ours{MotionParams()};
    // MOG2 as a victim detector would use it: learn the still scene, then freeze the model and
    // declare a victim after the same 3 frames with foreground (1-frame pauses allowed) as ours.
    auto mog = cv::createBackgroundSubtractorMOG2(500, 16.0, false);
    cv::Mat fg;
    Verdict a, b;
    int streak = 0, gap = 0;
    for (int i = 0; i < kFrames; ++i) {
      auto t0 = Clock::now();
      const auto r = ours.process(frames[i]);
      auto t1 = Clock::now();
      mog->apply(frames[i], fg, i < kLearn ? -1.0 : 0.0);
      auto t2 = Clock::now();
      ours_ms += ms(t1 - t0);
      mog_ms += ms(t2 - t1);
      ++timed;
      if (r.victim && !a.found) a = Verdict{true, r.victim_blob.centroid};
      cv::Point2d c;
      if (i >= kLearn && mogRegion(fg, &c)) {
        gap = 0;
        if (++streak >= 3 && !b.found) b = Verdict{true, c};
      } else if (++gap > 1) {
        streak = 0;
      }
    }
    const bool same = a.found == b.found && (!a.found || cv::norm(a.where - b.where) < 40.0);
    std::printf("  %-10s sequence: ours %s", names[static_cast<int>(kind)], a.found ? "victim" : "nothing");
    if (a.found) std::printf(" at (%.0f, %.0f)", a.where.x, a.where.y);
    std::printf(", MOG2 %s", b.found ? "victim" : "nothing");
    if (b.found) std::printf(" at (%.0f, %.0f)", b.where.x, b.where.y);
    std::printf("%s\n", kind == Kind::kLightStep ? (a.found ? "" : "  (ours cancels the light step)") : (same ? "  equal" : "  DIFFER"));
    if (kind != Kind::kLightStep) equal = equal && same;
  }
  const double ours_frame = ours_ms / timed, mog_frame = mog_ms / timed;
  std::printf("motion detector on 640 x 480 frames, %d frames, one thread:\n", timed);
  std::printf("  ours  %.3f ms a frame (target 1.5 ms)\n  MOG2  %.3f ms a frame\n", ours_frame, mog_frame);
  std::printf("  ratio MOG2 / ours: %.1fx (target 5x); detections on the waving and still sequences %s\n",
              mog_frame / ours_frame, equal ? "equal" : "DIFFER");
  return ours_frame < 1.5 && mog_frame / ours_frame >= 5.0 && equal ? 0 : 1;
}
