// SPDX-License-Identifier: BSD-3-Clause
// The SLAM's failure modes found on real logs, each on a recorded piece of the log where it
// happened (test/data/, cut from the Freiburg benchmark's bags with their relations), and the one
// parameter set that every tool reads.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/laser_log.h"
#include "rugbot_mapping/odometry_buffer.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/slam_config.h"
#include "rugbot_mapping/slam_params.h"

using namespace rugbot_mapping;

namespace {

const std::string kData = RUGBOT_MAPPING_TEST_DATA;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// config/rugbot.yaml's slam: section names every parameter, at the compiled default: the live
// nodelet (which may run without the file, in a test) and the offline tools map with one set.
TEST(SlamConfig, TheProjectsFileIsTheDefaults) {
  GraphSlamParams from_file = loadSlamConfig(RUGBOT_CONFIG);
  GraphSlamParams defaults;
  std::ifstream in(RUGBOT_CONFIG);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const SlamParam& p : slamParams(defaults)) {
    EXPECT_NE(text.find("\n  " + p.name + ":"), std::string::npos) << p.name << " is not in config/rugbot.yaml";
    EXPECT_DOUBLE_EQ(slamParam(from_file, p.name), slamParam(defaults, p.name)) << p.name;
  }
}

TEST(SlamConfig, BadFilesAreRefusedByName) {
  const auto refusal = [](const std::string& yaml) -> std::string {
    try {
      loadSlamConfig(writeTemp("slam_config.yaml", yaml));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refusal("slam:\n  loop_radios: 3.0\n").find("loop_radios"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  loop_candidates: 2.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  matching: maybe\n").find("matching"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  loop_sigma: -1\n").find("loop_sigma"), std::string::npos);
  EXPECT_NE(refusal("other:\n  a: 1\n").find("no 'slam:' section"), std::string::npos);
  EXPECT_EQ(refusal("slam:\n  map_rate: 2.0\n  loop_candidates: 2\n  matching: false\n"), "");
  EXPECT_THROW(loadSlamConfig("/nonexistent/rugbot.yaml"), std::runtime_error);
}

// The odometry at a scan's stamp lies between two samples: the motion between them, evenly.
TEST(OdometryBuffer, InterpolatesAlongTheMotion) {
  OdometryBuffer b;
  Pose2D p;
  EXPECT_FALSE(b.at(0.5, &p));
  b.add(0.0, Pose2D{0.0, 0.0, 0.0});
  EXPECT_FALSE(b.covers(0.5));
  EXPECT_FALSE(b.at(0.5, &p));
  EXPECT_TRUE(b.at(0.5, &p, 1.0));  // the last sample, within the tolerance
  b.add(1.0, Pose2D{1.0, 0.0, 0.4});
  EXPECT_TRUE(b.covers(0.5));
  ASSERT_TRUE(b.at(0.5, &p));
  EXPECT_NEAR(p.x, 0.5, 1e-12);  // half the motion, in the first sample's frame
  EXPECT_NEAR(p.theta, 0.2, 1e-12);
  ASSERT_TRUE(b.at(1.0, &p));
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  b.add(0.5, Pose2D{9.0, 9.0, 0.0});  // out of order: ignored
  ASSERT_TRUE(b.at(1.0, &p));
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}
