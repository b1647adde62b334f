// SPDX-License-Identifier: BSD-3-Clause
// world_check: loads an SDF world as the simulator does (libsdformat, the Rugbot plugins) and
// lets the robot settle at the world's start for two seconds of Bullet physics, without any
// sensor. It prints the world's bodies, victims and skipped elements and exits non-zero when
// the world cannot be used or the robot does not stand at its start (touching a body, falling,
// tilted): for a world written by hand or by worlds/random_arena.py, before a mission in it.
// With --drive, the robot then drives straight at SPEED [m/s] (flippers at --flipper [rad]) for
// --seconds and every event and a line each second are printed: what the tracks alone make of a
// step or a ramp, without the autonomy.
//
//   world_check WORLD.world [--urdf rugbot.urdf] [--drive SPEED [--flipper RAD] [--seconds S]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rugbot_driver/sim/sensor_mounts.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world_loader.h"

using namespace rugbot_driver::sim;

int main(int argc, char** argv) {
  std::string world_file, urdf;
  double drive = 0.0, flipper = 0.0, seconds = 10.0;
  bool driving = false;
  auto number = [](const char* text, double* out) {
    char* end = nullptr;
    *out = std::strtod(text, &end);
    return end && *end == '\0' && std::isfinite(*out);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--urdf" && i + 1 < argc) {
      urdf = argv[++i];
    } else if ((a == "--drive" || a == "--flipper" || a == "--seconds") && i + 1 < argc) {
      double* target = a == "--drive" ? &drive : a == "--flipper" ? &flipper : &seconds;
      if (!number(argv[++i], target) || (a == "--seconds" && !(seconds > 0.0))) {
        std::fprintf(stderr, "world_check: %s %s: a number%s\n", a.c_str(), argv[i], a == "--seconds" ? " > 0" : "");
        return 2;
      }
      driving = driving || a == "--drive";
    } else if (!a.empty() && a[0] != '-' && world_file.empty()) {
      world_file = a;
    } else {
      std::fprintf(stderr, "usage: world_check WORLD.world [--urdf rugbot.urdf] [--drive SPEED [--flipper RAD] [--seconds S]]\n");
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
    if (!problems.empty() || !driving) return problems.empty() ? 0 : 1;
    const double t0 = sim.time();
    int next_line = 1;
    while (sim.time() - t0 < seconds) {
      sim.command(rugbot_driver::TrackSpeeds{drive, drive, flipper});  // the driver's deadman wants fresh commands
      const SimOutput& out = sim.step();
      const Eigen::Vector3d p = out.robot.pose.translation();
      for (const SimEvent& e : out.events)
        std::printf("%.2f s: %s %s (%.3f m) at (%.2f, %.2f, %.3f)\n", sim.time() - t0, eventName(e.type), e.what.c_str(),
                    e.height, p.x(), p.y(), p.z());
      if (sim.time() - t0 >= next_line) {
        const double pitch = std::asin(std::clamp(-out.robot.pose.linear()(2, 0), -1.0, 1.0));
        std::printf("%.0f s: at (%.2f, %.2f, %.3f), pitch %.0f deg, flipper %.2f rad\n", sim.time() - t0, p.x(), p.y(), p.z(),
                    pitch * 180 / M_PI, out.robot.flipper);
        ++next_line;
      }
    }
    const Eigen::Vector3d end = sim.output().robot.pose.translation();
    std::printf("drove %.2f m/s for %.1f s (flipper %.2f rad): %.2f m from the start, %.3f m up\n", drive, seconds, flipper,
                (end.head<2>() - start.head<2>()).norm(), end.z() - start.z());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "world_check: %s\n", e.what());
    return 1;
  }
}
