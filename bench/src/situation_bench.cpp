// SPDX-License-Identifier: BSD-3-Clause
// Issue 5's core target: severities and the Situation for one front and one inclined scan
// together under 20 us on one core. The baseline in the same run is what a separate process
// would pay just to receive the same two scans: serialising and deserialising them with
// ros::serialization (a nodelet avoids that cost; the analysis should not cost much more).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <ros/serialization.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_perception/conversions.h"
#include "rugbot_perception/front_laser_severity.h"
#include "rugbot_perception/inclined_laser_hazards.h"
#include "rugbot_perception/situation_builder.h"
#include "rugbot_perception/stuck_detector.h"

#include "latency_report.h"

using namespace rugbot_perception;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kBeams = 682;
constexpr double kFov = 240.0 * M_PI / 180.0;

sensor_msgs::LaserScan emptyScan() {
  sensor_msgs::LaserScan s;
  s.angle_min = static_cast<float>(-kFov / 2);
  s.angle_max = static_cast<float>(kFov / 2);
  s.angle_increment = static_cast<float>(kFov / (kBeams - 1));
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  s.ranges.resize(kBeams);
  return s;
}

/** A 1.2 m wide corridor with a box 0.5 m ahead, URG-04LX noise (1 cm), a few error beams. */
sensor_msgs::LaserScan frontScan(std::mt19937* rng) {
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  sensor_msgs::LaserScan s = emptyScan();
  for (int i = 0; i < kBeams; ++i) {
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    double r = std::abs(0.6 / std::sin(a));                    // corridor walls
    if (std::abs(a) < 0.2) r = std::min(r, 0.5 / std::cos(a));  // the box
    s.ranges[i] = unit(*rng) < 0.02f ? NAN : static_cast<float>(std::min(r, 5.5)) + noise(*rng);
  }
  return s;
}

/** Flat floor seen by the laser pitched 77 deg down at 0.40 m, an 8 cm step to the left. */
sensor_msgs::LaserScan inclinedScan(std::mt19937* rng) {
  std::normal_distribution<float> noise(0.0f, 0.01f);
  sensor_msgs::LaserScan s = emptyScan();
  const double tilt = 77.0 * M_PI / 180.0;
  for (int i = 0; i < kBeams; ++i) {
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    const double h = (a > 0.4 && a < 0.5) ? 0.08 : 0.0;
    const double c = std::cos(a) * std::sin(tilt);
    s.ranges[i] = c > 0.05 ? static_cast<float>((0.40 - h) / c) + noise(*rng) : INFINITY;
  }
  return s;
}

}  // namespace

int main() {
  std::mt19937 rng(5);
  constexpr int kVariants = 64, kIterations = 20000;
  std::vector<sensor_msgs::LaserScan> fronts, inclined;
  for (int i = 0; i < kVariants; ++i) {
    fronts.push_back(frontScan(&rng));
    inclined.push_back(inclinedScan(&rng));
  }
  const FrontLaserSeverity front_severity{FrontLaserParams()};
  const InclinedLaserHazards hazards{InclinedLaserParams(), InclinedLaserMount{0.40, 77.0 * M_PI / 180.0}};
  const SituationBuilder builder{SituationParams()};
  StuckDetector stuck{StuckParams()};
  const AttitudeMonitor attitude{AttitudeParams()};

  // What the nodelet does for one front and one inclined scan (conversions included).
  std::vector<double> analysis;
  analysis.reserve(kIterations);
  double checksum = 0.0;
  for (int i = 0; i < kIterations; ++i) {
    const auto t0 = Clock::now();
    const LaserScan f = fromMsg(fronts[i % kVariants]);
    const LaserScan d = fromMsg(inclined[i % kVariants]);
    Situation s = builder.empty();
    SituationBuilder::applyFrontLaser(front_severity.compute(f), &s);
    SituationBuilder::applyInclinedLaser(hazards.compute(d, 0.01), &s);
    stuck.addOdometry(0.1 * i, 0.01 * i, 0.0, 0.0);
    SituationBuilder::applyStuck(stuck.stuck(), &s);
    SituationBuilder::applyAttitude(attitude.evaluate(0.02, 0.01), &s);
    SituationBuilder::applyStall(false, false, false, &s);
    analysis.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    checksum += s[Flag::kObstacle].severity + s[Flag::kDitch].severity;
  }

  // Baseline: serialise and deserialise the same two scans.
  std::vector<double> transport;
  transport.reserve(kIterations);
  std::vector<uint8_t> buffer(ros::serialization::serializationLength(fronts[0]) * 2);
  for (int i = 0; i < kIterations; ++i) {
    const auto t0 = Clock::now();
    for (const auto* msg : {&fronts[i % kVariants], &inclined[i % kVariants]}) {
      ros::serialization::OStream out(buffer.data(), static_cast<uint32_t>(buffer.size()));
      ros::serialization::serialize(out, *msg);
      sensor_msgs::LaserScan copy;
      ros::serialization::IStream in(buffer.data(), static_cast<uint32_t>(buffer.size()));
      ros::serialization::deserialize(in, copy);
      checksum += copy.ranges[341];
    }
    transport.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }

  const double a50 = rugbot_bench::percentile(analysis, 0.5), a99 = rugbot_bench::percentile(analysis, 0.99);
  const double t50 = rugbot_bench::percentile(transport, 0.5), t99 = rugbot_bench::percentile(transport, 0.99);
  std::printf("situation core, one front + one inclined scan (%d beams each), %d runs:\n", kBeams, kIterations);
  std::printf("  analysis   median %6.2f us  p99 %6.2f us  (target 20 us: median %.1fx under)\n", a50, a99, 20.0 / a50);
  std::printf("  baseline   median %6.2f us  p99 %6.2f us  (ros::serialization of the two scans)\n", t50, t99);
  std::printf("  ratio analysis / baseline: %.2f   [checksum %.1f]\n", a50 / t50, checksum);
  return a50 < 20.0 ? 0 : 1;
}
