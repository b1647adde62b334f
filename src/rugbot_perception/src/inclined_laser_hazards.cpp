// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/inclined_laser_hazards.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace rugbot_perception {

void InclinedLaserParams::validate() const {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(what);
  };
  check(max_beam_angle > 0.0 && max_beam_angle < M_PI / 2, "inclined laser: max_beam_angle must be in (0, 90) deg");
  check(front_half_angle > 0.0 && front_half_angle < max_beam_angle,
        "inclined laser: front_half_angle must be in (0, max_beam_angle)");
  check(obstacle_min >= 0.0 && obstacle_min < obstacle_max, "inclined laser: need 0 <= obstacle_min < obstacle_max");
  check(fall_min >= 0.0 && fall_min < fall_max, "inclined laser: need 0 <= fall_min < fall_max");
  check(swath_half_width > 0.0, "inclined laser: swath_half_width must be > 0");
  check(median_beams >= 1 && median_beams % 2 == 1 && median_beams <= 31,
        "inclined laser: median_beams must be odd, 1..31");
}

namespace {
/** Median of five by a 7-exchange network (Devillard's opt_med5): a fraction of nth_element's cost. */
double median5(double p0, double p1, double p2, double p3, double p4) {
  auto sort2 = [](double& x, double& y) {
    if (x > y) std::swap(x, y);
  };
  sort2(p0, p1);
  sort2(p3, p4);
  sort2(p0, p3);
  sort2(p1, p4);
  sort2(p1, p2);
  sort2(p2, p3);
  sort2(p1, p2);
  return p2;
}
}  // namespace

InclinedLaserHazards::InclinedLaserHazards(const InclinedLaserParams& params, const InclinedLaserMount& mount)
    : params_(params), mount_(mount) {
  params_.validate();
}

std::vector<double> InclinedLaserHazards::heights(const LaserScan& scan, double pitch) const {
  return heights(scan, pitch, nullptr);
}

std::vector<double> InclinedLaserHazards::heights(const LaserScan& scan, double pitch,
                                                  std::vector<double>* lateral) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const size_t n = scan.ranges.size();
  std::vector<double> h(n, nan);
  if (lateral) lateral->assign(n, nan);
  if (n == 0 || !(scan.angle_increment > 0.0f)) return h;
  const bool calibrated = calibration_.size() == n;
  const double s = std::sin(mount_.tilt + pitch);
  const double inc = scan.angle_increment;
  // Only the beams within +-max_beam_angle; cos(a) by rotating one step at a time, which
  // stays within 1e-13 of std::cos over a scan and costs a fraction of it.
  const double first = std::ceil((-params_.max_beam_angle - scan.angle_min) / inc);
  size_t i = static_cast<size_t>(std::max(0.0, first));
  double a = scan.angle_min + i * inc;
  double cos_a = std::cos(a), sin_a = std::sin(a);
  const double cos_inc = std::cos(inc), sin_inc = std::sin(inc);
  for (; i < n; ++i, a = scan.angle_min + i * inc) {
    if (a > params_.max_beam_angle) break;
    if (a >= -params_.max_beam_angle) {
      const float r = scan.ranges[i];
      const float d = scan.distance(i);  // -Inf becomes 0: an obstacle right at the sensor
      if (r == INFINITY) {
        h[i] = -std::numeric_limits<double>::infinity();  // no floor within range: a deep fall
        // Where flat ground would have been: the hole is at least that far out.
        if (lateral && s > 0.0) (*lateral)[i] = mount_.height * sin_a / (cos_a * s);
      } else if (!std::isnan(d)) {
        h[i] = mount_.height - d * cos_a * s - (calibrated ? calibration_[i] : 0.0);
        if (lateral) (*lateral)[i] = d * sin_a;
      }
    }
    const double c = cos_a * cos_inc - sin_a * sin_inc;
    sin_a = sin_a * cos_inc + cos_a * sin_inc;
    cos_a = c;
  }
  return h;
}

InclinedHazards InclinedLaserHazards::compute(const LaserScan& scan, double pitch) const {
  InclinedHazards out;
  std::vector<double> lateral;
  const std::vector<double> h = heights(scan, pitch, &lateral);
  std::array<double, 31> window;  // median_beams <= 31
  const int n = static_cast<int>(h.size());
  const int k = params_.median_beams / 2;
  auto ramp = [](double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); };
  bool seen_front = false, seen_left = false, seen_right = false;
  for (int i = 0; i < n; ++i) {
    if (std::isnan(h[i])) continue;
    // Median of the beam's neighbourhood; a beam whose neighbours are mostly missing keeps its own.
    double v = h[i];
    if (k > 0) {
      int m = 0;
      for (int j = std::max(0, i - k); j <= std::min(n - 1, i + k); ++j)
        if (!std::isnan(h[j])) window[m++] = h[j];
      if (m == 5) {
        v = median5(window[0], window[1], window[2], window[3], window[4]);  // the usual case
      } else if (m > k) {
        std::nth_element(window.begin(), window.begin() + m / 2, window.begin() + m);
        v = window[m / 2];
      }
    }
    const double a = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    const double obstacle = v > 0 ? ramp(v, params_.obstacle_min, params_.obstacle_max) : 0.0;
    const double fall = v < 0 ? ramp(-v, params_.fall_min, params_.fall_max) : 0.0;
    out.obstacle |= v >= params_.obstacle_min;
    // A beam without a flat-ground place (pitched past the vertical) counts as in the way.
    const bool in_swath = !(std::abs(lateral[i]) > params_.swath_half_width);
    if (in_swath) {
      out.ditch |= -v >= params_.fall_min;
      out.deepest = std::max(out.deepest, -v);
    }
    out.highest = std::max(out.highest, v);
    const bool front = std::abs(a) < params_.front_half_angle;
    double* o = front ? &out.obstacle_front : (a > 0 ? &out.obstacle_left : &out.obstacle_right);
    double* f = front ? &out.fall_front : (a > 0 ? &out.fall_left : &out.fall_right);
    (front ? seen_front : (a > 0 ? seen_left : seen_right)) = true;
    *o = std::max(*o, obstacle);
    *f = std::max(*f, fall);
  }
  if (!seen_front) out.obstacle_front = 1.0;
  if (!seen_left) out.obstacle_left = 1.0;
  if (!seen_right) out.obstacle_right = 1.0;
  out.blind = !(seen_front && seen_left && seen_right);
  out.obstacle |= out.blind;
  return out;
}

std::vector<double> InclinedLaserHazards::calibrate(const InclinedLaserHazards& uncalibrated,
                                                    const std::vector<LaserScan>& scans, double pitch) {
  if (scans.empty()) return {};
  const size_t n = scans.front().ranges.size();
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  InclinedLaserHazards raw(uncalibrated.params_, uncalibrated.mount_);
  for (const auto& scan : scans) {
    if (scan.ranges.size() != n) continue;
    const std::vector<double> h = raw.heights(scan, pitch);
    for (size_t i = 0; i < n; ++i)
      if (std::isfinite(h[i])) {
        sum[i] += h[i];
        ++count[i];
      }
  }
  for (size_t i = 0; i < n; ++i) sum[i] = count[i] ? sum[i] / count[i] : 0.0;
  return sum;
}

void InclinedLaserHazards::saveCalibration(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write the inclined-laser calibration to " + path);
  f.precision(9);
  f << "# rugbot inclined-laser flat-ground calibration: one offset [m] a beam\n";
  for (double c : calibration_) f << c << "\n";
  if (!f) throw std::runtime_error("writing the inclined-laser calibration to " + path + " failed");
}

void InclinedLaserHazards::loadCalibration(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read the inclined-laser calibration " + path);
  std::vector<double> values;
  std::string line;
  int number = 0;
  while (std::getline(f, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(line, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || !std::isfinite(v) || std::abs(v) > 1.0)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": not an offset in metres: '" + line + "'");
    values.push_back(v);
  }
  calibration_ = std::move(values);
}

}  // namespace rugbot_perception
