// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/cube_bridge.h"

namespace rugbot_driver {
namespace sim {

CubeBridge::CubeBridge(const std::string& link) : firmware_(motors_, cube::FirmwareParams()) {
  if (!link.empty()) pty_.link(link);
}

TrackSpeeds CubeBridge::beforeStep() {
  uint8_t buffer[512];
  for (std::size_t n; (n = pty_.read(buffer, sizeof(buffer), 0)) > 0;) firmware_.receive(buffer, n);
  return motors_.target_;
}

void CubeBridge::afterStep(const RobotState& robot, double dt, double time) {
  cube::MotorReadings& r = motors_.readings_;
  r.left_travel += robot.left.belt_speed * dt;
  r.right_travel += robot.right.belt_speed * dt;
  r.flipper = robot.flipper;
  r.left_current = robot.left.current;
  r.right_current = robot.right.current;
  r.flipper_current = robot.flipper_current;
  r.left_stalled = robot.left.stalled;
  r.right_stalled = robot.right.stalled;
  firmware_.tick(time);
  const std::vector<uint8_t> out = firmware_.takeOutput();
  if (!out.empty()) pty_.write(out.data(), out.size());
}

}  // namespace sim
}  // namespace rugbot_driver
