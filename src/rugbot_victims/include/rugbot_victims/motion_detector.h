// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "rugbot_victims/blob.h"

namespace rugbot_victims {

struct MotionParams {
  int work_width = 160;           ///< frames are reduced to this width first [pixels]
  int calibration_frames = 4;     ///< frame pairs that measure the scene's noise (0.8 s at 5 Hz)
  double k_sigma = 5.0;           ///< a pixel moves when its change exceeds k_sigma noise sigmas
  double min_threshold = 6.0;     ///< [grey levels] the threshold never goes below this
  double min_area = 0.002;        ///< a blob covers at least this fraction of the image
  int confirm_frames = 3;         ///< consecutive frames with motion at the same place
  double max_jump = 0.15;         ///< [fraction of the width] the blob may move between them
  int max_gap = 1;                ///< frames without motion a streak survives (a turn of the movement)
  void validate() const;
};

/** @brief What one frame gave. */
struct MotionResult {
  bool calibrating = true;   ///< still measuring the noise: nothing is detected yet
  std::vector<Blob> blobs;   ///< moving regions in this frame
  bool victim = false;       ///< motion seen at the same place in confirm_frames frames in a row
  Blob victim_blob;          ///< the latest of them
  double threshold = 0.0;    ///< [grey levels] in use
};

/**
 * Motion of a victim in the webcam while the robot stands still (paper Sec. III-B): successive
 * frames, reduced and grey, are compared after cancelling a global change of light (each frame
 * is scaled to the previous one's mean brightness). The noise of the scene is measured over the
 * first `calibration_frames` differences (a robust sigma from the median absolute difference),
 * and a pixel moves when its change exceeds `k_sigma` of it; isolated pixels are opened away and
 * regions smaller than `min_area` dropped. A victim is declared after `confirm_frames` frames in
 * a row with motion near the same place. Call reset() whenever the robot moves.
 */
class MotionDetector {
 public:
  explicit MotionDetector(const MotionParams& params);

  /** @brief A frame (CV_8UC3 BGR/RGB or CV_8UC1); throws std::invalid_argument for another type. */
  MotionResult process(const cv::Mat& frame);
  /** @brief Forget the scene: the robot moved, or the camera changed. */
  void reset();
  /** @brief How long the robot must stand still for a victim to be found, at `frame_rate` [Hz]. */
  double stillTimeNeeded(double frame_rate) const;

 private:
  MotionParams params_;
  cv::Mat previous_, grey_, scaled_, diff_, mask_;
  cv::Size input_size_;
  double previous_mean_ = 0.0;
  std::vector<double> noise_samples_;
  double threshold_ = 0.0;
  int streak_ = 0, gap_ = 0;
  cv::Point2d last_centroid_;
};

}  // namespace rugbot_victims
