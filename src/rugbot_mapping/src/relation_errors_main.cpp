// SPDX-License-Identifier: BSD-3-Clause
// relation_errors TRAJECTORY.tum RELATIONS
// Scores any SLAM's trajectory (TUM: timestamp x y z qx qy qz qw) with the relation metric of
// Kuemmerle et al. 2009: the mean and standard deviation of the absolute translational [m] and
// rotational [deg] errors of the relations' relative poses. Relations without a pose within 1 ms
// of both their times are counted, not scored.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/scan_slam.h"

int main(int argc, char** argv) {
  using namespace rugbot_mapping;
  if (argc != 3) {
    std::fprintf(stderr, "usage: relation_errors TRAJECTORY.tum RELATIONS\n");
    return 2;
  }
  try {
    std::vector<StampedPose> trajectory = readTum(argv[1]);
    // The metric looks poses up by time; other tools may write them out of order.
    std::stable_sort(trajectory.begin(), trajectory.end(), [](const StampedPose& a, const StampedPose& b) { return a.time < b.time; });
    const RelationErrors e = relationErrors(trajectory, readRelations(argv[2]));
    if (e.scored == 0) {
      std::fprintf(stderr, "relation_errors: no relation has poses in %s (%zu without)\n", argv[1], e.missing);
      return 1;
    }
    std::printf("%s\n", describe(e).c_str());
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "relation_errors: %s\n", ex.what());
    return 1;
  }
  return 0;
}
