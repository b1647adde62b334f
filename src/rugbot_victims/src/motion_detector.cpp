// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/motion_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rugbot_victims {

void MotionParams::validate() const {
  if (work_width < 16) throw std::invalid_argument("motion: work_width must be >= 16");
  if (calibration_frames < 1) throw std::invalid_argument("motion: calibration_frames must be >= 1");
  if (!(k_sigma > 0.0) || !(min_threshold > 0.0)) throw std::invalid_argument("motion: k_sigma and min_threshold must be > 0");
  if (!(min_area > 0.0 && min_area < 1.0)) throw std::invalid_argument("motion: min_area must be in (0, 1)");
  if (confirm_frames < 1) throw std::invalid_argument("motion: confirm_frames must be >= 1");
  if (!(max_jump > 0.0)) throw std::invalid_argument("motion: max_jump must be > 0");
  if (max_gap < 0) throw std::invalid_argument("motion: max_gap must be >= 0");
}

MotionDetector::MotionDetector(const MotionParams& params) : params_(params) { params_.validate(); }

void MotionDetector::reset() {
  previous_.release();
  noise_samples_.clear();
  threshold_ = 0.0;
  streak_ = gap_ = 0;
}

double MotionDetector::stillTimeNeeded(double frame_rate) const {
  // One frame to start, the calibration differences, then the confirming frames.
  return (1 + params_.calibration_frames + params_.confirm_frames) / frame_rate;
}

MotionResult MotionDetector::process(const cv::Mat& frame) {
  if (frame.empty() || frame.depth() != CV_8U || (frame.channels() != 1 && frame.channels() != 3))
    throw std::invalid_argument("motion: frames must be 8-bit grey or 3-channel colour");
  if (frame.size() != input_size_) {
    input_size_ = frame.size();
    reset();
  }
  // Reduce first: every later step then costs a sixteenth of the full frame's.
  const int w = std::min(params_.work_width, frame.cols);
  const int h = std::max(1, frame.rows * w / frame.cols);
  // Grey first: OpenCV's area reduction of one channel costs a third of three (0.1 against 0.29 ms
  // at 640 x 480), more than the conversion at full size adds.
  const cv::Mat* grey_full = &frame;
  if (frame.channels() == 3) {
    cv::cvtColor(frame, scaled_, cv::COLOR_BGR2GRAY);
    grey_full = &scaled_;
  }
  cv::resize(*grey_full, grey_, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  MotionResult out;
  const double mean = std::max(1.0, cv::mean(grey_)[0]);
  if (previous_.empty()) {
    grey_.copyTo(previous_);
    previous_mean_ = mean;
    return out;
  }
  // A global change of light scales every pixel alike: undo it before comparing.
  grey_.convertTo(scaled_, CV_8U, previous_mean_ / mean);
  cv::absdiff(scaled_, previous_, diff_);
  grey_.copyTo(previous_);
  previous_mean_ = mean;

  if (static_cast<int>(noise_samples_.size()) < params_.calibration_frames) {
    // Robust sigma of this difference image: 1.4826 * median(|d|) (the differences are >= 0;
    // their median is that of the absolute values). A histogram gives the median in one pass.
    int hist[256] = {0};
    for (int r = 0; r < diff_.rows; ++r) {
      const uint8_t* p = diff_.ptr<uint8_t>(r);
      for (int c = 0; c < diff_.cols; ++c) ++hist[p[c]];
    }
    const int half = diff_.rows * diff_.cols / 2;
    int median = 0;
    for (int acc = 0; median < 255 && (acc += hist[median]) <= half;) ++median;
    noise_samples_.push_back(1.4826 * std::max(median, 1));
    if (static_cast<int>(noise_samples_.size()) == params_.calibration_frames) {
      std::vector<double> s = noise_samples_;
      std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
      threshold_ = std::max(params_.min_threshold, params_.k_sigma * s[s.size() / 2]);
    }
    return out;
  }
  out.calibrating = false;
  out.threshold = threshold_;
  // No opening: a victim breathing 2 px a frame leaves crescents 2 px wide; at k_sigma = 5 lone
  // noise pixels are rare, and min_area removes them.
  cv::threshold(diff_, mask_, threshold_, 255, cv::THRESH_BINARY);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask_, labels, stats, centroids, 8, CV_32S);
  const double scale = static_cast<double>(frame.cols) / w;
  const double min_area = params_.min_area * w * h;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
    Blob b;
    b.box = cv::Rect(cvRound(stats.at<int>(i, cv::CC_STAT_LEFT) * scale), cvRound(stats.at<int>(i, cv::CC_STAT_TOP) * scale),
                     cvRound(stats.at<int>(i, cv::CC_STAT_WIDTH) * scale), cvRound(stats.at<int>(i, cv::CC_STAT_HEIGHT) * scale)) &
            cv::Rect(0, 0, frame.cols, frame.rows);
    b.centroid = cv::Point2d(centroids.at<double>(i, 0) * scale, centroids.at<double>(i, 1) * scale);
    b.area = stats.at<int>(i, cv::CC_STAT_AREA) * scale * scale;
    b.mask = labels == i;  // at the reduced size: locateBlob scales it
    out.blobs.push_back(std::move(b));
  }
  if (out.blobs.empty()) {
    // A waving or breathing victim stands still at each turn of its movement: a short pause
    // keeps the streak, a longer one ends it.
    if (++gap_ > params_.max_gap) streak_ = 0;
    return out;
  }
  gap_ = 0;
  // The moving region is all of this frame's blobs together: a body moving sideways shows as
  // two crescents, one at each edge, which must count as one victim.
  Blob all;
  all.mask = cv::Mat::zeros(mask_.size(), CV_8U);
  all.box = out.blobs.front().box;
  for (const Blob& b : out.blobs) {
    all.mask |= b.mask;
    all.box |= b.box;
    all.centroid += b.centroid * b.area;
    all.area += b.area;
  }
  all.centroid /= all.area;
  const double jump = std::hypot(all.centroid.x - last_centroid_.x, all.centroid.y - last_centroid_.y);
  streak_ = (streak_ > 0 && jump <= params_.max_jump * frame.cols) ? streak_ + 1 : 1;
  last_centroid_ = all.centroid;
  if (streak_ >= params_.confirm_frames) {
    out.victim = true;
    out.victim_blob = std::move(all);
  }
  return out;
}

}  // namespace rugbot_victims
