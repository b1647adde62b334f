// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/front_laser_severity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rugbot_perception {

void FrontLaserParams::validate() const {
  auto fraction = [](double lo, double hi, const char* name) {
    if (!(lo >= 0.0 && hi <= 1.0 && lo < hi))
      throw std::invalid_argument(std::string(name) + " fractions must satisfy 0 <= min < max <= 1");
  };
  fraction(f_right_min, f_right_max, "right");
  fraction(f_front_min, f_front_max, "front");
  fraction(f_left_min, f_left_max, "left");
  if (!(d_min > 0.0 && d_min < d_max)) throw std::invalid_argument("need 0 < d_min < d_max");
  if (!(d_sd > 0.0 && d_sd < d_shd)) throw std::invalid_argument("need 0 < d_sd < d_shd");
  if (!(d_side_max >= d_sd)) throw std::invalid_argument("need d_side_max >= d_sd");
  if (!(d_ignore_side > 0.0)) throw std::invalid_argument("need d_ignore_side > 0");
}

FrontLaserSeverity::FrontLaserSeverity(const FrontLaserParams& params) : p_(params) {
  p_.validate();
}

void FrontLaserSeverity::sector(std::size_t n, double f_min, double f_max, std::size_t* first,
                                std::size_t* last) {
  *first = static_cast<std::size_t>(std::ceil(n * f_min));
  *last = std::min(n, static_cast<std::size_t>(std::ceil(n * f_max)));
}

float FrontLaserSeverity::shortest(const LaserScan& scan, std::size_t first, std::size_t last) {
  float best = NAN;
  for (std::size_t i = first; i < last; ++i) {
    const float d = scan.distance(i);
    if (!std::isnan(d) && !(d >= best)) best = d;  // !(d >= NaN) takes the first valid beam
  }
  return best;
}

double FrontLaserSeverity::sideSeverity(float d, bool* obstacle) const {
  // Algorithm III.1
  if (!(d <= p_.d_side_max)) return 0.0;  // obstacle flag not set by this side
  *obstacle = true;
  if (d <= p_.d_sd) return 1.0;
  return std::exp(-p_.gamma() * (d - p_.d_sd));
}

FrontSeverities FrontLaserSeverity::compute(const LaserScan& scan) const {
  FrontSeverities s;
  const std::size_t n = scan.ranges.size();
  std::size_t a, b;
  auto sectorShortest = [&](double f_min, double f_max) {
    sector(n, f_min, f_max, &a, &b);
    return shortest(scan, a, b);
  };
  const float right = sectorShortest(p_.f_right_min, p_.f_right_max);
  const float left = sectorShortest(p_.f_left_min, p_.f_left_max);
  const float front = sectorShortest(p_.f_front_min, p_.f_front_max);

  // A sector without a single valid beam is blind: report it as blocked, never as free.
  auto blind = [&](float d, double* severity) {
    if (!std::isnan(d)) return false;
    *severity = 1.0;
    s.error = s.obstacle = true;
    return true;
  };
  if (!blind(right, &s.right)) s.right = sideSeverity(right, &s.obstacle);
  if (!blind(left, &s.left)) s.left = sideSeverity(left, &s.obstacle);
  if (blind(front, &s.front)) return s;

  // Algorithm III.2, as written: the ramp reaches (d_max - d) / (d_max - d_min), which is near
  // 0 just below d_IgnoreSide, then jumps to 0.1 at it (with the paper's d_max = d_IgnoreSide).
  if (front <= p_.d_min) {
    s.front = 1.0;
    s.obstacle = true;
  } else if (front >= p_.d_ignore_side) {
    s.front = 0.1;
    s.left *= 0.2;
    s.right *= 0.2;
  } else {
    s.front = std::max(0.0, (p_.d_max - front) / (p_.d_max - p_.d_min));
    s.obstacle = true;
  }
  return s;
}

}  // namespace rugbot_perception
