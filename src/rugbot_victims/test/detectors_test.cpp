// SPDX-License-Identifier: BSD-3-Clause
// The detectors on synthetic image sequences, seeded: a moving blob is found, static noise,
// camera noise and a global brightness step are not; a warm blob is found, a hot decoy is not.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "rugbot_victims/blob_locator.h"
#include "rugbot_victims/co2_monitor.h"
#include "rugbot_victims/motion_detector.h"
#include "rugbot_victims/thermal_detector.h"

namespace rugbot_victims {
namespace {

/** A textured scene (fixed pattern, seeded) with camera noise of sigma `noise` grey levels. */
class Scene {
 public:
  Scene(int w, int h, double noise, unsigned seed) : rng_(seed), noise_(noise) {
    background_ = cv::Mat(h, w, CV_8UC3);
    cv::randu(background_, cv::Scalar::all(40), cv::Scalar::all(160));
    cv::GaussianBlur(background_, background_, cv::Size(7, 7), 2.0);  // texture, not pixel noise
  }
  /** The scene with a skin-coloured victim at x (pixels), brightness scaled by `gain`. */
  cv::Mat frame(double victim_x = -1.0, double gain = 1.0) {
    cv::Mat f = background_.clone();
    if (victim_x >= 0) cv::ellipse(f, cv::Point(cvRound(victim_x), f.rows / 2), cv::Size(f.cols / 10, f.rows / 12), 0, 0, 360,
                                   cv::Scalar(110, 140, 190), cv::FILLED);
    cv::Mat n(f.size(), CV_32FC3);
    cv::randn(n, 0.0, noise_);
    cv::Mat g;
    f.convertTo(g, CV_32FC3, gain);
    g += n;
    g.convertTo(f, CV_8UC3);
    return f;
  }
  cv::RNG rng_;

 private:
  cv::Mat background_;
  double noise_;
};

TEST(MotionDetector, AMovingVictimIsFoundAfterConfirmFramesInARow) {
  Scene scene(640, 480, 2.0, 1);
  cv::theRNG().state = 11;
  MotionDetector d{MotionParams()};
  int frames = 0;
  MotionResult r;
  // Still for calibration (no motion), then a victim waving 8 px back and forth.
  for (int i = 0; i < 5; ++i, ++frames) EXPECT_FALSE(d.process(scene.frame(312)).victim);
  for (int i = 0; !r.victim && i < 10; ++i, ++frames) r = d.process(scene.frame(320 + (i % 2 ? -8 : 8)));
  ASSERT_TRUE(r.victim) << "threshold " << r.threshold;
  EXPECT_EQ(frames, 1 + 4 + 3);  // first frame, 4 calibration differences, 3 confirming frames
  EXPECT_NEAR(r.victim_blob.centroid.x, 320, 60);
  EXPECT_NEAR(r.victim_blob.centroid.y, 240, 40);
  EXPECT_DOUBLE_EQ(d.stillTimeNeeded(5.0), 8 / 5.0);
}

TEST(MotionDetector, StaticSceneCameraNoiseAndALightStepAreNoVictim) {
  for (double noise : {0.5, 2.0, 6.0}) {
    Scene scene(640, 480, noise, 2);
    cv::theRNG().state = 12;
    MotionDetector d{MotionParams()};
    int blobs = 0;
    for (int i = 0; i < 60; ++i) {
      const double gain = i < 30 ? 1.0 : 1.3;  // the lights come on at frame 30 (nothing saturates)
      const MotionResult r = d.process(scene.frame(320, gain));
      EXPECT_FALSE(r.victim) << "noise " << noise << ", frame " << i;
      blobs += static_cast<int>(r.blobs.size());
    }
    EXPECT_EQ(blobs, 0) << "noise " << noise;
  }
}

TEST(MotionDetector, MovingTheRobotRestartsCalibration) {
  Scene scene(160, 120, 2.0, 3);
  MotionDetector d{MotionParams()};
  for (int i = 0; i < 6; ++i) d.process(scene.frame());
  EXPECT_FALSE(d.process(scene.frame()).calibrating);
  d.reset();
  EXPECT_TRUE(d.process(scene.frame()).calibrating);
  EXPECT_THROW(d.process(cv::Mat(10, 10, CV_32FC1)), std::invalid_argument);
}

cv::Mat ambient(int w = 160, int h = 120) {
  cv::Mat t(h, w, CV_32FC1);
  cv::randn(t, 20.0, 0.1);
  return t;
}

TEST(ThermalDetector, AWarmPersonIsFoundAndAHotDecoyIsNot) {
  cv::theRNG().state = 5;
  cv::Mat t = ambient();
  cv::rectangle(t, cv::Rect(30, 60, 30, 20), cv::Scalar(36.5), cv::FILLED);  // a person
  cv::Mat heater(t.size(), CV_32FC1, cv::Scalar(0));
  cv::rectangle(heater, cv::Rect(110, 40, 20, 40), cv::Scalar(40.0), cv::FILLED);  // +40 = 60 deg C
  cv::GaussianBlur(heater, heater, cv::Size(9, 9), 2.0);  // its rim passes through 30-40 deg C
  t += heater;
  std::vector<Blob> decoys;
  const auto blobs = ThermalDetector(ThermalParams()).detect(t, &decoys);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid.x, 44.5, 1.0);
  EXPECT_NEAR(blobs[0].centroid.y, 69.5, 1.0);
  EXPECT_NEAR(blobs[0].temperature, 36.5, 0.1);
  EXPECT_GE(decoys.size(), 1u) << "the heater's rim is in the band and must be seen as a decoy";
  for (const Blob& d : decoys) EXPECT_GT(d.centroid.x, 100);
}

TEST(ThermalDetector, SmallWarmSpotsAndColdAreNothing) {
  cv::Mat t = ambient();
  cv::rectangle(t, cv::Rect(10, 10, 3, 3), cv::Scalar(35.0), cv::FILLED);  // 9 px: a hot cup
  t.at<float>(50, 50) = NAN;
  EXPECT_TRUE(ThermalDetector(ThermalParams()).detect(t).empty());
  EXPECT_THROW(ThermalDetector(ThermalParams()).detect(cv::Mat(4, 4, CV_8UC1)), std::invalid_argument);
  ThermalParams bad;
  bad.decoy_temperature = 35.0;
  EXPECT_THROW(ThermalDetector{bad}, std::invalid_argument);
}

TEST(BlobLocator, TheDepthBehindTheBlobPlacesIt) {
  const Pinhole cam = Pinhole::fromFov(160, 120, 0.785);
  // A wall of points 2 m ahead, and a victim 1.2 m ahead, 0.3 m to the left.
  std::vector<Eigen::Vector3f> points;
  for (float y = -1.0f; y <= 1.0f; y += 0.02f)
    for (float z = -0.5f; z <= 0.5f; z += 0.02f) points.emplace_back(2.0f, y, z);
  for (float y = 0.2f; y <= 0.4f; y += 0.01f)
    for (float z = -0.2f; z <= 0.0f; z += 0.01f) points.emplace_back(1.2f, y, z);
  cv::Point c;
  ASSERT_TRUE(cam.project(Eigen::Vector3f(1.2f, 0.3f, -0.1f), &c));
  EXPECT_LT(c.x, 80);  // left of centre
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, c, 5, cv::Scalar(255), cv::FILLED);
  const auto l = locateBlob(mask, cam, points);
  ASSERT_TRUE(l);
  EXPECT_NEAR(l->position.x(), 1.2, 0.01);
  EXPECT_NEAR(l->position.y(), 0.3, 0.05);
  EXPECT_NEAR(l->position.z(), -0.1, 0.05);
  EXPECT_FALSE(locateBlob(mask, cam, {})) << "nothing measured behind it";
  // The near side's median moved on along the ray by `beyond`: the body's centre.
  LocateParams on;
  on.beyond = 0.15;
  const auto beyond = locateBlob(mask, cam, points, on);
  ASSERT_TRUE(beyond);
  EXPECT_NEAR(beyond->position.norm(), l->position.norm() + 0.15f, 1e-4);
  EXPECT_NEAR(beyond->position.normalized().dot(l->position.normalized()), 1.0f, 1e-5);
}

TEST(BlobLocator, TheBodyIsTheSurfaceFillingTheBlobNotTheWallBehindItOrAFrameBeforeIt) {
  // A warm blob 8 px in radius, the body behind its inner 4 px at 3 m, the wall at its back
  // (3.45 m) behind the fringe: the cameras' parallax gives the outline the wall's depth. Left of
  // the blob's centre a door's frame at 1.5 m hides part of the fringe: most of the blob's
  // points are not of the body.
  const Pinhole cam = Pinhole::fromFov(160, 120, 0.785);
  const cv::Point centre(90, 60);
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, centre, 8, cv::Scalar(255), cv::FILLED);
  std::vector<Eigen::Vector3f> points;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const double r = std::hypot(u - centre.x, v - centre.y);
      const float range = r <= 4.0 ? 3.0f : (u < centre.x - 5 ? 1.5f : 3.45f);
      points.push_back(Eigen::Vector3f(1.0f, (cam.cx - u) / cam.f, (cam.cy - v) / cam.f).normalized() * range);
    }
  LocateParams all, surfaces;
  surfaces.surface_gap = 0.2;
  const auto median = locateBlob(mask, cam, points, all);
  const auto body = locateBlob(mask, cam, points, surfaces);
  ASSERT_TRUE(median && body);
  EXPECT_GT(std::abs(median->position.norm() - 3.0f), 0.2f) << "the median of all points is not on the body";
  EXPECT_NEAR(body->position.norm(), 3.0, 0.01);
  cv::Point at;
  ASSERT_TRUE(cam.project(body->position, &at));
  EXPECT_LE(std::hypot(at.x - centre.x, at.y - centre.y), 1.5);
  EXPECT_EQ(body->support, median->support) << "coverage and support count every point behind the blob";
  // One surface only (a body filling its blob): the same place as the median's.
  std::vector<Eigen::Vector3f> flat;
  for (const Eigen::Vector3f& p : points) flat.push_back(p.normalized() * 2.0f);
  const auto one = locateBlob(mask, cam, flat, surfaces), one_median = locateBlob(mask, cam, flat, all);
  ASSERT_TRUE(one && one_median);
  EXPECT_LT((one->position - one_median->position).norm(), 1e-4);
}

/**
 * What a SwissRanger 8 cm right of the camera measures of a wall `range` ahead: its `cols` x
 * `rows` pixels over 47.5 x 39.6 deg (the simulator's), in the camera's frame.
 */
std::vector<Eigen::Vector3f> swissRangerWall(float range, int cols, int rows) {
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3f origin(0.0f, -0.08f, 0.0f);
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) {
      const float az = 0.829f * ((c + 0.5f) / cols - 0.5f), el = 0.691f * ((r + 0.5f) / rows - 0.5f);
      const Eigen::Vector3f ray(1.0f, std::tan(az), std::tan(el));
      points.push_back(origin + ray * ((range - origin.x()) / ray.x()));
    }
  return points;
}

TEST(BlobLocator, ABlobMostlyOutsideTheDepthCamerasViewHasNoPlace) {
  // The webcam sees 60 deg, the SwissRanger 47.5. Mission run 11's pocket victim: a blob at the
  // webcam's left edge, columns 11-29 of 160, only its right strip in the SwissRanger's view.
  const Pinhole webcam = Pinhole::fromFov(160, 120, 1.047);
  const std::vector<Eigen::Vector3f> points = swissRangerWall(1.6f, 176, 144);
  cv::Mat edge(120, 160, CV_8UC1, cv::Scalar(0)), middle = edge.clone();
  cv::rectangle(edge, cv::Point(11, 66), cv::Point(29, 117), cv::Scalar(255), cv::FILLED);
  cv::rectangle(middle, cv::Point(70, 66), cv::Point(88, 117), cv::Scalar(255), cv::FILLED);
  LocateParams any, strict;
  strict.min_coverage = 0.3;
  const auto placed = locateBlob(edge, webcam, points, any);
  ASSERT_TRUE(placed) << "min_coverage 0: placed on the few points it has";
  EXPECT_LT(placed->coverage, 0.2);
  EXPECT_GE(placed->support, 5);
  EXPECT_FALSE(locateBlob(edge, webcam, points, strict));
  const auto seen = locateBlob(middle, webcam, points, strict);
  ASSERT_TRUE(seen) << "a blob in the depth camera's view";
  EXPECT_NEAR(seen->coverage, 1.0, 0.15);
  EXPECT_NEAR(seen->position.x(), 1.6, 1e-3);
  // A coarser cloud (the replay bag's SwissRanger at a quarter of its pixels) is judged alike.
  const auto coarse = locateBlob(middle, webcam, swissRangerWall(1.6f, 88, 72), strict);
  ASSERT_TRUE(coarse);
  EXPECT_NEAR(coarse->coverage, 1.0, 0.15);
  EXPECT_FALSE(locateBlob(edge, webcam, swissRangerWall(1.6f, 88, 72), strict));
}

TEST(BlobLocator, BadParametersAreRefused) {
  EXPECT_NO_THROW(LocateParams().validate());
  for (double coverage : {-0.1, 1.5, 0.0 / 0.0}) {
    LocateParams bad;
    bad.min_coverage = coverage;
    EXPECT_THROW(bad.validate(), std::invalid_argument) << coverage;
  }
  LocateParams bad;
  bad.min_support = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = LocateParams();
  bad.beyond = -0.1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  for (double gap : {-0.1, 1.0 / 0.0, 0.0 / 0.0}) {
    bad = LocateParams();
    bad.surface_gap = gap;
    EXPECT_THROW(bad.validate(), std::invalid_argument) << gap;
  }
}

TEST(Co2Monitor, ARiseAboveTheBackgroundIsEvidenceAndTheBackgroundClimbsSlowly) {
  Co2Monitor m{Co2Params()};
  EXPECT_DOUBLE_EQ(m.update(420, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(m.update(600, 0.5), 0.0);  // +180: below the 300 ppm rise
  EXPECT_NEAR(m.update(1170, 1.0), (1170 - 425.0) / 1500.0, 1e-9);  // background 420 + 5 ppm/s * 1 s
  for (double t = 1.5; t < 30; t += 0.5) m.update(1170, t);
  EXPECT_GT(m.update(1170, 30.0), 0.3) << "standing at the victim must not make its plume the background";
  EXPECT_DOUBLE_EQ(m.update(410, 30.5), 0.0);
  EXPECT_DOUBLE_EQ(m.background(), 410);
  Co2Monitor beside{Co2Params()};  // started next to a victim: its plume is not the background
  EXPECT_NEAR(beside.update(1000, 0.0), (1000 - 420.0) / 1500.0, 1e-9);
}

}  // namespace
}  // namespace rugbot_victims

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "rugbot_victims/victims_report.h"

namespace rugbot_victims {
TEST(VictimsReport, ATableAndTheImagesARescueTeamCanRead) {
  const std::string dir = ::testing::TempDir() + "rugbot_report_test";
  std::filesystem::remove_all(dir);
  VictimsReport report(dir, "map");
  Victim v;
  v.id = 1;
  v.x = 2.0;
  v.y = -1.5;
  v.evidence = {0.5, 0.9, 0.0};
  v.detections = 7;
  v.temperature = 36.5;
  v.first_seen = 10.0;
  v.last_seen = 12.0;
  cv::Mat thermal(120, 160, CV_32FC1, cv::Scalar(20.0f));
  EXPECT_EQ(report.saveThermal(1, thermal), "victim_1_thermal.png");
  EXPECT_EQ(report.saveCamera(1, cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 128, 255))), "victim_1_camera.png");
  report.write({v});
  std::ifstream f(dir + "/victims.md");
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_NE(text.str().find("| 1 | pending | 2.00 | -1.50 |"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("[victim_1_camera.png](victim_1_camera.png)"), std::string::npos);
  EXPECT_EQ(cv::imread(dir + "/victim_1_camera.png").cols, 480) << "enlarged for reading";
  EXPECT_THROW(VictimsReport("/proc/rugbot-no-such-dir/x", "map"), std::runtime_error);
}
}  // namespace rugbot_victims
