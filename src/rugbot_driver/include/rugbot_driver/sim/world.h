// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace rugbot_driver {
namespace sim {

/** @brief A collision geometry in its body's frame (SDF conventions: box and cylinder centred). */
struct Shape {
  enum class Type { Box, Cylinder, Sphere, Plane, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edge lengths [m]
  double radius = 0.0;                             ///< cylinder, sphere [m]
  double length = 0.0;                             ///< cylinder along its z axis [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< plane; the plane passes the origin
  std::vector<Eigen::Vector3f> vertices;              ///< mesh, already scaled
  std::vector<Eigen::Vector3i> triangles;             ///< mesh vertex indices
};

/** @brief What the cameras see of a surface. */
struct Surface {
  Eigen::Vector3f color{0.6f, 0.6f, 0.6f};  ///< diffuse RGB in [0, 1]
  double temperature = 20.0;                 ///< [deg C], ambient unless a plugin says otherwise
  double friction = 1.0;                     ///< Coulomb coefficient against the tracks
};

/** @brief One static collision element of the world. */
struct Body {
  std::string name;  ///< model::link::collision, for messages
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the world frame
  Shape shape;
  Surface surface;
  int victim = -1;  ///< index into World::victims when this body is part of a victim
};

/** @brief A victim: an SDF model carrying the rugbot_victim plugin (docs/world_format.md). */
struct Victim {
  std::string name;
  int id = 0;                                          ///< 1, 2, 3 ... in file order
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< model origin in the world [m]
  double temperature = 36.5;                           ///< [deg C]
  double motion = 0.0;   ///< amplitude of the periodic movement [m], 0 = still
  double period = 2.0;   ///< of the movement [s]
  double co2 = 0.0;      ///< ppm above background at the source
};

/** @brief Everything the simulator needs from a world file. */
struct World {
  std::string name;
  std::string file;
  std::vector<Body> bodies;
  std::vector<Victim> victims;
  Eigen::Isometry3d robot_start = Eigen::Isometry3d::Identity();  ///< `<rugbot_start>` or origin
  double ambient_temperature = 20.0;                                ///< [deg C]
  double co2_background = 400.0;                                    ///< [ppm]
};

}  // namespace sim
}  // namespace rugbot_driver
