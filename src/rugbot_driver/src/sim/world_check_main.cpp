// SPDX-License-Identifier: BSD-3-Clause
// world_check: loads an SDF world as the simulator does (libsdformat, the Rugbot plugins) and
// lets the robot settle at the world's start for two seconds of Bullet physics, without any
// sensor. It prints the world's bodies, victims and skipped elements and exits non-zero when
// the world cannot be used or the robot does not stand at its start (touching a body, falling,
// tilted): for a world written by hand or by worlds/random_arena.py, before a mission in it.
//
//   world_check WORLD.world [--urdf rugbot.urdf]
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rugbot_driver/sim/sensor_mounts.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world_loader.h"

using namespace rugbot_driver::sim;

int main(int argc, char** argv) {
  std::string world_file, urdf;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--urdf" && i + 1 < argc) {
      urdf = argv[++i];
    } else if (!a.empty() && a[0] != '-' && world_file.empty()) {
      world_file = a;
    } else {
      std::fprintf(stderr, "usage: world_check WORLD.world [--urdf rugbot.urdf]\n");
      return 2;
    }
  }
  if (world_file.empty()) {
    std::fprintf(stderr, "usage: world_check WORLD.world [--urdf rugbot.urdf]\n");
    return 2;
  }
  try {
    std::vector<std::string> warnings;
    World world = loadWorld(world_file, &warnings);
    for (const std::string& w : warnings) std::printf("skipped: %s\n", w.c_str());
    std::printf("%s: %zu bodies, %zu victims\n", world_file.c_str(), world.bodies.size(), world.victims.size());
    for (const Victim& v : world.victims)
      std::printf("victim %d %s at (%.2f, %.2f, %.2f): %.1f deg C, motion %.3f m, CO2 %.0f ppm\n", v.id, v.name.c_str(),
                  v.position.x(), v.position.y(), v.position.z(), v.temperature, v.motion, v.co2);
    SimulatorParams params;
    if (!urdf.empty()) params.mounts = mountsFromUrdfFile(urdf);
    params.cameras = false;
    const Eigen::Vector3d start = world.robot_start.translation();
    Simulator sim(world, params);
    std::vector<std::string> problems;
    for (int i = 0, steps = static_cast<int>(2.0 * params.physics_rate); i < steps; ++i) {
      const SimOutput& out = sim.step();
      for (const SimEvent& e : out.events) problems.push_back(std::string(eventName(e.type)) + " " + e.what);
    }
    const RobotState& robot = sim.output().robot;
    const Eigen::Vector3d at = robot.pose.translation();
    const double tilt = std::acos(std::min(1.0, robot.pose.linear()(2, 2)));
    std::printf("robot after 2 s at (%.2f, %.2f, %.2f), tilted %.1f deg, %s\n", at.x(), at.y(), at.z(), tilt * 180 / M_PI,
                robot.in_contact ? "standing" : "in the air");
    if ((at.head<2>() - start.head<2>()).norm() > 0.05) problems.push_back("the robot slid from its start");
    if (tilt > 10.0 * M_PI / 180) problems.push_back("the robot stands tilted");
    if (!robot.in_contact) problems.push_back("the robot is not standing");
    for (const std::string& p : problems) std::printf("problem: %s\n", p.c_str());
    return problems.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "world_check: %s\n", e.what());
    return 1;
  }
}
