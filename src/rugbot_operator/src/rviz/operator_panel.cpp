// SPDX-License-Identifier: BSD-3-Clause
#include "operator_panel.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <rviz/config.h>
#include <std_srvs/Trigger.h>

#include "rugbot_msgs/ConfirmVictim.h"
#include "rugbot_msgs/Situation.h"
#include "rugbot_msgs/TrackCommand.h"
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

namespace rugbot_operator {

/** @brief The keyboard teleop's focus target: records which driving keys are held. */
class TeleopPad : public QLabel {
 public:
  explicit TeleopPad(QWidget* parent) : QLabel(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setAlignment(Qt::AlignCenter);
    setFrameStyle(QFrame::StyledPanel);
    setMinimumHeight(36);
    showHeld();
  }
  TeleopKeys keys;

 protected:
  void keyPressEvent(QKeyEvent* e) override {
    if (!e->isAutoRepeat() && set(e->key(), true)) return;
    QLabel::keyPressEvent(e);
  }
  void keyReleaseEvent(QKeyEvent* e) override {
    if (!e->isAutoRepeat() && set(e->key(), false)) return;
    QLabel::keyReleaseEvent(e);
  }
  void focusOutEvent(QFocusEvent* e) override {
    keys = TeleopKeys{};  // keys released elsewhere never arrive here
    showHeld();
    QLabel::focusOutEvent(e);
  }
  void focusInEvent(QFocusEvent* e) override {
    showHeld();
    QLabel::focusInEvent(e);
  }

 private:
  bool set(int key, bool down) {
    switch (key) {
      case Qt::Key_Up: case Qt::Key_W: keys.forward = down; break;
      case Qt::Key_Down: case Qt::Key_S: keys.backward = down; break;
      case Qt::Key_Left: case Qt::Key_A: keys.left = down; break;
      case Qt::Key_Right: case Qt::Key_D: keys.right = down; break;
      default: return false;
    }
    showHeld();
    return true;
  }
  void showHeld() {
    setText(hasFocus() ? (keys.any() ? "driving (arrows / WASD)" : "keyboard teleop: arrows or WASD")
                       : "click here to drive with the keyboard");
  }
};

namespace {
const char* const kModes[] = {"STOPPED", "RUNNING", "TELEOP", "STALE"};  // AutonomyState's order
const char* const kStates[] = {"pending", "confirmed", "discarded"};
}  // namespace

OperatorPanel::OperatorPanel(QWidget* parent) : rviz::Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel("Robot"));
  robot_edit_ = new QLineEdit;
  robot_edit_->setPlaceholderText("namespace (empty: the root)");
  top->addWidget(robot_edit_);
  layout->addLayout(top);

  auto* buttons = new QHBoxLayout;
  start_button_ = new QPushButton("Start autonomy");
  stop_button_ = new QPushButton("Stop");
  buttons->addWidget(start_button_);
  buttons->addWidget(stop_button_);
  layout->addLayout(buttons);

  auto* grid = new QGridLayout;
  mode_label_ = new QLabel("-");
  behaviour_label_ = new QLabel("-");
  flags_label_ = new QLabel("-");
  flags_label_->setWordWrap(true);
  message_label_ = new QLabel;
  message_label_->setWordWrap(true);
  grid->addWidget(new QLabel("Mode"), 0, 0);
  grid->addWidget(mode_label_, 0, 1);
  grid->addWidget(new QLabel("Behaviour"), 1, 0);
  grid->addWidget(behaviour_label_, 1, 1);
  grid->addWidget(new QLabel("Flags"), 2, 0);
  grid->addWidget(flags_label_, 2, 1);
  grid->addWidget(message_label_, 3, 0, 1, 2);
  layout->addLayout(grid);

  stale_label_ = new QLabel;
  stale_label_->setWordWrap(true);
  layout->addWidget(stale_label_);

  victims_table_ = new QTableWidget(0, 4);
  victims_table_->setHorizontalHeaderLabels({"#", "state", "x, y [m]", "evidence"});
  victims_table_->horizontalHeader()->setStretchLastSection(true);
  victims_table_->verticalHeader()->setVisible(false);
  victims_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  victims_table_->setSelectionMode(QAbstractItemView::SingleSelection);
  victims_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(new QLabel("Victims"));
  layout->addWidget(victims_table_, 1);
  auto* answer = new QHBoxLayout;
  confirm_button_ = new QPushButton("Confirm");
  reject_button_ = new QPushButton("Reject");
  answer->addWidget(confirm_button_);
  answer->addWidget(reject_button_);
  layout->addLayout(answer);

  pad_ = new TeleopPad(this);
  layout->addWidget(pad_);
  auto* joy = new QHBoxLayout;
  joystick_check_ = new QCheckBox("Joystick");
  joystick_edit_ = new QLineEdit("/dev/input/js0");
  joy->addWidget(joystick_check_);
  joy->addWidget(joystick_edit_);
  layout->addLayout(joy);
  teleop_label_ = new QLabel;
  layout->addWidget(teleop_label_);

  connect(robot_edit_, &QLineEdit::editingFinished, this, &OperatorPanel::setRobot);
  connect(start_button_, &QPushButton::clicked, this, &OperatorPanel::startAutonomy);
  connect(stop_button_, &QPushButton::clicked, this, &OperatorPanel::stopAutonomy);
  connect(confirm_button_, &QPushButton::clicked, this, [this] { answerVictim(true); });
  connect(reject_button_, &QPushButton::clicked, this, [this] { answerVictim(false); });
  connect(joystick_check_, &QCheckBox::toggled, this, &OperatorPanel::setJoystick);
  connect(joystick_edit_, &QLineEdit::editingFinished, this, &OperatorPanel::setJoystick);
  connect(&timer_, &QTimer::timeout, this, &OperatorPanel::tick);

  links_.watch("autonomy/state", 1.0);
  links_.watch("situation", 1.0);
  links_.watch("scan_front", 1.0);
  links_.watch("odom", 1.0);
}

void OperatorPanel::onInitialize() {
  subscribe();
  timer_.start(100);
}

void OperatorPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString robot, joystick;
  bool joystick_on = false;
  if (config.mapGetString("Robot", &robot)) robot_edit_->setText(robot);
  if (config.mapGetString("Joystick", &joystick)) joystick_edit_->setText(joystick);
  setRobot();
  if (config.mapGetBool("Joystick Enabled", &joystick_on)) joystick_check_->setChecked(joystick_on);
}

void OperatorPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Robot", robot_edit_->text());
  config.mapSetValue("Joystick", joystick_edit_->text());
  config.mapSetValue("Joystick Enabled", joystick_check_->isChecked());
}

void OperatorPanel::setRobot() {
  const std::string robot = robot_edit_->text().trimmed().toStdString();
  if (robot == robot_ && state_sub_) return;
  robot_ = robot;
  subscribe();
}

void OperatorPanel::subscribe() {
  nh_ = ros::NodeHandle(robot_);
  links_.reset();
  victims_table_->setRowCount(0);
  mode_label_->setText("-");
  behaviour_label_->setText("-");
  flags_label_->setText("-");
  state_sub_ = nh_.subscribe("autonomy/state", 5, &OperatorPanel::onState, this);
  victims_sub_ = nh_.subscribe("victims", 5, &OperatorPanel::onVictims, this);
  situation_sub_ = nh_.subscribe<rugbot_msgs::Situation>("situation", 1, [this](const rugbot_msgs::Situation::ConstPtr&) { heard("situation"); });
  scan_sub_ = nh_.subscribe<sensor_msgs::LaserScan>("scan_front", 1, [this](const sensor_msgs::LaserScan::ConstPtr&) { heard("scan_front"); });
  odom_sub_ = nh_.subscribe<nav_msgs::Odometry>("odom", 1, [this](const nav_msgs::Odometry::ConstPtr&) { heard("odom"); });
  teleop_pub_ = nh_.advertise<rugbot_msgs::TrackCommand>("teleop/track_cmd", 1);
}

void OperatorPanel::callTrigger(const std::string& service) {
  std_srvs::Trigger t;
  ros::ServiceClient c = nh_.serviceClient<std_srvs::Trigger>(service);
  if (!c.call(t)) message_label_->setText(QString::fromStdString(nh_.resolveName(service) + ": no answer"));
  else if (!t.response.success) message_label_->setText(QString::fromStdString(t.response.message));
}

void OperatorPanel::startAutonomy() { callTrigger("autonomy/start"); }
void OperatorPanel::stopAutonomy() { callTrigger("autonomy/stop"); }

void OperatorPanel::answerVictim(bool accept) {
  const int row = victims_table_->currentRow();
  if (row < 0) {
    message_label_->setText("choose a victim in the list first");
    return;
  }
  rugbot_msgs::ConfirmVictim srv;
  srv.request.id = victims_table_->item(row, 0)->text().toUInt();
  srv.request.accept = accept;
  ros::ServiceClient c = nh_.serviceClient<rugbot_msgs::ConfirmVictim>("victims/confirm");
  if (!c.call(srv)) message_label_->setText("victims/confirm: no answer");
  else if (!srv.response.success) message_label_->setText(QString::fromStdString(srv.response.message));
}

void OperatorPanel::onState(const rugbot_msgs::AutonomyState::ConstPtr& msg) {
  heard("autonomy/state");
  mode_label_->setText(msg->mode < 4 ? kModes[msg->mode] : "?");
  behaviour_label_->setText(QString::fromStdString(msg->behaviour.empty() ? "-" : msg->behaviour));
  QStringList flags;
  for (const auto& f : msg->flags_set) flags << QString::fromStdString(f);
  flags_label_->setText(flags.isEmpty() ? "-" : flags.join(", "));
  if (!msg->message.empty()) message_label_->setText(QString::fromStdString(msg->message));
}

void OperatorPanel::onVictims(const rugbot_msgs::VictimArray::ConstPtr& msg) {
  const int selected = victims_table_->currentRow() >= 0 ? victims_table_->item(victims_table_->currentRow(), 0)->text().toInt() : -1;
  victims_table_->setRowCount(static_cast<int>(msg->victims.size()));
  for (std::size_t i = 0; i < msg->victims.size(); ++i) {
    const auto& v = msg->victims[i];
    const int row = static_cast<int>(i);
    victims_table_->setItem(row, 0, new QTableWidgetItem(QString::number(v.id)));
    victims_table_->setItem(row, 1, new QTableWidgetItem(v.state < 3 ? kStates[v.state] : "?"));
    victims_table_->setItem(row, 2, new QTableWidgetItem(QString("%1, %2").arg(v.position.x, 0, 'f', 2).arg(v.position.y, 0, 'f', 2)));
    victims_table_->setItem(row, 3, new QTableWidgetItem(QString("motion %1 heat %2 CO2 %3")
                                                             .arg(v.motion_evidence, 0, 'f', 1)
                                                             .arg(v.thermal_evidence, 0, 'f', 1)
                                                             .arg(v.co2_evidence, 0, 'f', 1)));
    if (static_cast<int>(v.id) == selected) victims_table_->selectRow(row);
  }
}

void OperatorPanel::setJoystick() {
  joystick_.close();
  if (!joystick_check_->isChecked()) {
    teleop_label_->clear();
    return;
  }
  const std::string path = joystick_edit_->text().trimmed().toStdString();
  teleop_label_->setText(joystick_.open(path) ? QString::fromStdString("joystick " + path + ": hold the deadman button to drive")
                                              : QString::fromStdString(joystick_.error()));
}

void OperatorPanel::tick() {
  // Staleness, in wall time: a stopped simulator and a lost link both show.
  const auto stale = links_.stale(ros::WallTime::now().toSec());
  QStringList quiet;
  for (const auto& s : stale)
    quiet << (s.age < 0 ? QString::fromStdString(s.name + " never heard")
                        : QString("%1 silent %2 s").arg(QString::fromStdString(s.name)).arg(s.age, 0, 'f', 1));
  stale_label_->setText(quiet.isEmpty() ? "<span style='color:#2a2'>all streams live</span>"
                                        : "<span style='color:#d22'><b>STALE:</b> " + quiet.join(", ") + "</span>");
  // Teleop: the joystick first (deadman held), then held keys; each command takes over at once.
  std::optional<TeleopCommand> cmd;
  if (joystick_check_->isChecked() && !joystick_.isOpen() && ++joystick_retry_ % 10 == 0) setJoystick();
  if (joystick_.isOpen() && !joystick_.poll()) teleop_label_->setText(QString::fromStdString(joystick_.error()));
  if (joystick_.isOpen()) cmd = mapping_.fromJoystick(joystick_.state());
  if (!cmd && pad_->hasFocus() && pad_->keys.any()) cmd = mapping_.fromKeys(pad_->keys);
  if (cmd || was_driving_) {
    rugbot_msgs::TrackCommand m;
    m.header.stamp = ros::Time::now();
    m.left = cmd ? cmd->left : 0.0;  // one zero when the operator lets go: the robot stops
    m.right = cmd ? cmd->right : 0.0;
    teleop_pub_.publish(m);
  }
  was_driving_ = cmd.has_value();
}

}  // namespace rugbot_operator

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_operator::OperatorPanel, rviz::Panel)
