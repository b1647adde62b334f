// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <memory>
#include <string>

#include <QTimer>
#include <ros/ros.h>
#include <rviz/panel.h>

#include "rugbot_msgs/AutonomyState.h"
#include "rugbot_msgs/VictimArray.h"
#include "rugbot_operator/joystick.h"
#include "rugbot_operator/link_monitor.h"
#include "rugbot_operator/teleop_mapping.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;
class QCheckBox;

namespace rugbot_operator {

class TeleopPad;

/**
 * The operator station (the paper's GUI, Fig. 2) as an rviz panel, for one robot at a time (its
 * namespace is chosen in the panel): start and stop the autonomy; the mode, the behaviour and the
 * flags set; the victims with confirm and reject; teleop from the keyboard (click the pad, then
 * arrows or WASD) and from a Linux joystick (hold the deadman button), either of which takes over
 * from the autonomy at once; and a red line naming every stream that went quiet.
 * ROS callbacks run on rviz's GUI thread, so they touch the widgets directly.
 */
class OperatorPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit OperatorPanel(QWidget* parent = nullptr);
  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private Q_SLOTS:
  void setRobot();
  void startAutonomy();
  void stopAutonomy();
  void answerVictim(bool accept);
  void tick();  // 10 Hz: teleop, joystick, stale streams
  void setJoystick();

 private:
  void subscribe();
  void callTrigger(const std::string& service);
  void onState(const rugbot_msgs::AutonomyState::ConstPtr& msg);
  void onVictims(const rugbot_msgs::VictimArray::ConstPtr& msg);
  void heard(const std::string& stream) { links_.heard(stream, ros::WallTime::now().toSec()); }

  std::string robot_;  ///< namespace, "" = the root
  ros::NodeHandle nh_;
  ros::Subscriber state_sub_, victims_sub_, situation_sub_, scan_sub_, odom_sub_;
  ros::Publisher teleop_pub_;
  LinkMonitor links_;
  TeleopMapping mapping_;
  JoystickDevice joystick_;
  bool was_driving_ = false;
  int joystick_retry_ = 0;

  QLineEdit* robot_edit_;
  QLabel *mode_label_, *behaviour_label_, *flags_label_, *message_label_, *stale_label_, *teleop_label_;
  QPushButton *start_button_, *stop_button_, *confirm_button_, *reject_button_;
  QTableWidget* victims_table_;
  TeleopPad* pad_;
  QLineEdit* joystick_edit_;
  QCheckBox* joystick_check_;
  QTimer timer_;
};

}  // namespace rugbot_operator
