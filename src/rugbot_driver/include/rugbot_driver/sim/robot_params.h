// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_driver {
namespace sim {

/**
 * @brief Geometry, mass and motors of the simulated Rugbot. The defaults match urdf/rugbot.urdf
 * (a 0.50 m long, 0.50 m wide base with 0.13 m track wheels and 0.26 m front flippers, 35 kg);
 * the frame is base_link: on the ground below the centre of the footprint, x forward.
 */
struct RobotParams {
  double mass = 35.0;                 ///< [kg]
  double com_height = 0.10;           ///< centre of mass above base_link: batteries ride low [m]
  double chassis_length = 0.40;       ///< body between the tracks; the track wheels reach past it [m]
  double chassis_width = 0.34;
  double chassis_height = 0.25;
  double chassis_clearance = 0.08;    ///< underside of the body above the ground [m]
  double track_length = 0.50;         ///< overall, wheel to wheel [m]
  double track_width = 0.08;
  double wheel_radius = 0.13;         ///< track end wheels (Remark 3.2's 13 cm) [m]
  double track_separation = 0.42;     ///< between the track centre lines [m]
  double flipper_pivot_x = 0.25;      ///< flipper axle ahead of base_link [m] (URDF flipper joints)
  double flipper_length = 0.26;       ///< axle to tip [m]
  double flipper_radius = 0.04;       ///< half the flipper's thickness [m]
  double flipper_separation = 0.55;   ///< flippers ride outside the tracks [m]
  double flipper_speed = 1.0;         ///< [rad/s]
  double max_track_speed = 1.75;      ///< [m/s] (paper Table I V_Fwd)
  double max_track_accel = 3.0;       ///< [m/s^2] of the belts
  double min_flipper = -1.57;         ///< [rad]
  double max_flipper = 1.57;
  double track_friction = 1.0;        ///< rubber on the arena, combined with a surface's mu
  double motor_stall_force = 140.0;   ///< tractive force per track at stall, under its grip [N]
  double motor_force_per_amp = 25.0;  ///< [N/A]
  double motor_idle_current = 0.4;    ///< [A]
  double battery_voltage = 24.0;      ///< [V]

  /** @brief Throws std::invalid_argument naming the first bad value. */
  void validate() const;
};

}  // namespace sim
}  // namespace rugbot_driver
