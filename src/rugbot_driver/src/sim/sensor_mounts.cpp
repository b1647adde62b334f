// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/sensor_mounts.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace rugbot_driver {
namespace sim {

namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

Eigen::Isometry3d chain(const urdf::ModelInterface& model, const std::string& base, const std::string& frame) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  urdf::LinkConstSharedPtr link = model.getLink(frame);
  if (!link) throw std::runtime_error("URDF has no link '" + frame + "'");
  while (link->name != base) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) throw std::runtime_error("URDF link '" + frame + "' is not below '" + base + "'");
    if (joint->type != urdf::Joint::FIXED)
      throw std::runtime_error("URDF joint '" + joint->name + "' above sensor '" + frame + "' is not fixed");
    t = toEigen(joint->parent_to_joint_origin_transform) * t;
    link = model.getLink(joint->parent_link_name);
  }
  return t;
}

}  // namespace

SensorMounts mountsFromUrdf(const std::string& urdf_xml, const std::string& base_frame) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("robot description does not parse as URDF");
  SensorMounts m;
  m.laser_front = chain(*model, base_frame, "laser_front");
  m.laser_down = chain(*model, base_frame, "laser_down");
  m.imu = chain(*model, base_frame, "imu_link");
  m.camera = chain(*model, base_frame, "camera_link");
  m.thermal = chain(*model, base_frame, "thermal_link");
  m.swissranger = chain(*model, base_frame, "swissranger_link");
  m.stereo = chain(*model, base_frame, "stereo_link");
  m.co2 = chain(*model, base_frame, "co2_link");
  return m;
}

SensorMounts mountsFromUrdfFile(const std::string& path, const std::string& base_frame) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read the URDF " + path);
  std::stringstream s;
  s << f.rdbuf();
  return mountsFromUrdf(s.str(), base_frame);
}

}  // namespace sim
}  // namespace rugbot_driver
