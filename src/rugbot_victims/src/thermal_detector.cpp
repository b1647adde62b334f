// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/thermal_detector.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rugbot_victims {

void ThermalParams::validate() const {
  if (!(min_temperature < max_temperature)) throw std::invalid_argument("thermal: need min_temperature < max_temperature");
  if (!(decoy_temperature >= max_temperature))
    throw std::invalid_argument("thermal: decoy_temperature must be >= max_temperature");
  if (!(min_area > 0.0 && min_area < 1.0)) throw std::invalid_argument("thermal: min_area must be in (0, 1)");
  if (decoy_margin < 0) throw std::invalid_argument("thermal: decoy_margin must be >= 0");
}

ThermalDetector::ThermalDetector(const ThermalParams& params) : params_(params) { params_.validate(); }

std::vector<Blob> ThermalDetector::detect(const cv::Mat& celsius, std::vector<Blob>* decoys) const {
  if (celsius.empty() || celsius.type() != CV_32FC1)
    throw std::invalid_argument("thermal: images must be CV_32FC1 in deg C");
  cv::Mat band, hot, labels, stats, centroids;
  cv::inRange(celsius, params_.min_temperature, params_.max_temperature, band);
  cv::compare(celsius, params_.decoy_temperature, hot, cv::CMP_GT);  // NaN compares false
  const int n = cv::connectedComponentsWithStats(band, labels, stats, centroids, 8, CV_32S);
  const double min_area = params_.min_area * celsius.total();
  std::vector<Blob> out;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
    Blob b;
    b.box = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                     stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    b.centroid = cv::Point2d(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    b.area = stats.at<int>(i, cv::CC_STAT_AREA);
    b.mask = labels == i;
    b.temperature = cv::mean(celsius, b.mask)[0];
    // Hotter pixels next to the region: it is the rim of a hotter object.
    const int m = params_.decoy_margin;
    const cv::Rect around = cv::Rect(b.box.x - m, b.box.y - m, b.box.width + 2 * m, b.box.height + 2 * m) &
                            cv::Rect(0, 0, celsius.cols, celsius.rows);
    cv::Mat grown;
    cv::dilate(b.mask(around), grown, cv::Mat::ones(2 * m + 1, 2 * m + 1, CV_8U));
    const bool decoy = cv::countNonZero(grown & hot(around)) > 0;
    if (!decoy)
      out.push_back(std::move(b));
    else if (decoys)
      decoys->push_back(std::move(b));
  }
  return out;
}

}  // namespace rugbot_victims
