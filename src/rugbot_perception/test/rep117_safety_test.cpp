// SPDX-License-Identifier: BSD-3-Clause
// REP 117 safety: 10^5 random scans with an obstacle inside d_min and 0-90 % of the beams
// replaced by NaN, +-Inf, 0 or out-of-range values. The front severity must never fall below
// what the valid beams demand (1.0 for a valid return within d_min).
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "rugbot_perception/front_laser_severity.h"

using namespace rugbot_perception;

TEST(Rep117Safety, InvalidBeamsNeverHideAnObstacleInsideDmin) {
  const FrontLaserParams params;
  FrontLaserSeverity sev(params);
  std::mt19937 rng(117);
  std::uniform_int_distribution<int> beams_dist(100, 1081);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       0.0f, 0.01f, 7.5f, 100.0f};
  int checked = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const int n = beams_dist(rng);
    LaserScan scan;
    scan.range_min = 0.02f;
    scan.range_max = 5.6f;
    scan.ranges.resize(n);
    for (float& r : scan.ranges) r = static_cast<float>(0.02 + unit(rng) * 5.5);
    std::size_t first, last;
    FrontLaserSeverity::sector(n, params.f_front_min, params.f_front_max, &first, &last);
    const std::size_t hit = first + static_cast<std::size_t>(unit(rng) * (last - first - 1));
    scan.ranges[hit] = static_cast<float>(0.03 + unit(rng) * (params.d_min - 0.04));
    // Corrupt up to 90 % of the beams, but never the obstacle beam: it is the valid demand.
    const double corrupt = 0.9 * unit(rng);
    for (int i = 0; i < n; ++i)
      if (static_cast<std::size_t>(i) != hit && unit(rng) < corrupt) scan.ranges[i] = bad[rng() % 6];
    const FrontSeverities s = sev.compute(scan);
    ASSERT_DOUBLE_EQ(s.front, 1.0) << "trial " << trial << ": " << n << " beams, obstacle at beam "
                                   << hit << " " << scan.ranges[hit] << " m";
    ASSERT_TRUE(s.obstacle);
    ++checked;
  }
  EXPECT_EQ(checked, 100000);
}

TEST(Rep117Safety, SidesNeverBelowTheirValidDemand) {
  const FrontLaserParams params;
  FrontLaserSeverity sev(params);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    LaserScan scan;
    scan.range_min = 0.02f;
    scan.range_max = 5.6f;
    scan.ranges.assign(682, 4.0f);
    const float d = static_cast<float>(0.05 + unit(rng) * 0.6);  // within d_SideMax
    scan.ranges[600] = d;
    scan.ranges[341] = 0.3f;  // front in the ramp, so sides are not damped
    for (int i = 0; i < 682; ++i)
      if (i != 600 && i != 341 && unit(rng) < 0.9) scan.ranges[i] = -std::numeric_limits<float>::quiet_NaN();
    const double demand = d <= params.d_sd ? 1.0 : std::exp(-params.gamma() * (d - params.d_sd));
    ASSERT_GE(sev.compute(scan).left, demand - 1e-9) << "trial " << trial;
  }
}
