// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "rugbot_driver/cube/firmware.h"
#include "rugbot_driver/cube/pseudo_terminal.h"
#include "rugbot_driver/sim/physics.h"

namespace rugbot_driver {
namespace sim {

/**
 * Hardware in the loop: the Cube's firmware on a pseudo-terminal whose motors are the simulated
 * robot's. The real driver, codec and serial code talk to it as to the robot; the firmware
 * runs on sim time (its deadman and report rates), and its encoders integrate the simulated
 * belts.
 */
class CubeBridge {
 public:
  /** @param link a symbolic link to the pty for the driver's `port` ("" for none). */
  explicit CubeBridge(const std::string& link);

  const std::string& slavePath() const { return pty_.slavePath(); }
  /** @brief Before a step: takes what the driver sent; returns the motors' targets. */
  TrackSpeeds beforeStep();
  /** @brief After a step of `dt` [s] ending at `time`: encoders, currents, reports to the driver. */
  void afterStep(const RobotState& robot, double dt, double time);
  bool deadmanStopped() const { return firmware_.deadmanStopped(); }

 private:
  /** The simulated robot's motors as the firmware sees them. */
  class SimMotors : public cube::Motors {
   public:
    void drive(const TrackSpeeds& target) override { target_ = target; }
    cube::MotorReadings read() const override { return readings_; }
    TrackSpeeds target_;
    cube::MotorReadings readings_;
  };

  cube::PseudoTerminal pty_;
  SimMotors motors_;
  cube::CubeFirmware firmware_;
};

}  // namespace sim
}  // namespace rugbot_driver
