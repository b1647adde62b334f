// SPDX-License-Identifier: BSD-3-Clause
// The operator station's ROS-free parts: the joystick device (real reads, through a FIFO carrying
// the kernel's js_event records), the teleop mapping and the stale-stream monitor.
#include <fcntl.h>
#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "rugbot_operator/joystick.h"
#include "rugbot_operator/link_monitor.h"
#include "rugbot_operator/teleop_mapping.h"

using namespace rugbot_operator;

namespace {
js_event event(uint8_t type, uint8_t number, int16_t value) {
  js_event e{};
  e.time = 1234;
  e.type = type;
  e.number = number;
  e.value = value;
  return e;
}

struct Fifo {
  Fifo() {
    char tmpl[] = "/tmp/rugbot_js_XXXXXX";
    dir = mkdtemp(tmpl);
    path = dir + "/js0";
    EXPECT_EQ(mkfifo(path.c_str(), 0600), 0);
  }
  ~Fifo() {
    if (writer >= 0) close(writer);
    unlink(path.c_str());
    rmdir(dir.c_str());
  }
  void openWriter() { writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK); }
  void write(const js_event& e, std::size_t bytes = sizeof(js_event)) {
    ASSERT_EQ(::write(writer, &e, bytes), static_cast<ssize_t>(bytes));
  }
  std::string dir, path;
  int writer = -1;
};
}  // namespace

TEST(JoystickDevice, ReadsTheKernelsEventsIncludingTheInitialStateAndPartialRecords) {
  Fifo fifo;
  JoystickDevice js;
  ASSERT_TRUE(js.open(fifo.path)) << js.error();  // a reader may open a FIFO before its writer
  fifo.openWriter();
  ASSERT_GE(fifo.writer, 0);
  EXPECT_TRUE(js.poll());
  EXPECT_TRUE(js.state().axes.empty());
  fifo.write(event(JS_EVENT_AXIS | JS_EVENT_INIT, 1, 0));
  fifo.write(event(JS_EVENT_BUTTON | JS_EVENT_INIT, 4, 0));
  fifo.write(event(JS_EVENT_AXIS, 1, -32767));
  fifo.write(event(JS_EVENT_BUTTON, 4, 1));
  js_event half = event(JS_EVENT_AXIS, 0, 16384);
  fifo.write(half, 5);
  EXPECT_TRUE(js.poll());
  EXPECT_DOUBLE_EQ(js.state().axis(1), -1.0);
  EXPECT_TRUE(js.state().button(4));
  EXPECT_DOUBLE_EQ(js.state().axis(0), 0.0) << "half a record is not applied";
  ASSERT_EQ(::write(fifo.writer, reinterpret_cast<const char*>(&half) + 5, 3), 3);
  EXPECT_TRUE(js.poll());
  EXPECT_NEAR(js.state().axis(0), 0.5, 1e-4);
  // The writer goes away (a pad unplugged): poll says so, and nothing stays pressed.
  close(fifo.writer);
  fifo.writer = -1;
  EXPECT_FALSE(js.poll());
  EXPECT_FALSE(js.isOpen());
  EXPECT_FALSE(js.state().button(4));
  EXPECT_FALSE(js.error().empty());
}

TEST(JoystickDevice, ANonexistentDeviceSaysWhy) {
  JoystickDevice js;
  EXPECT_FALSE(js.open("/dev/input/no_such_js"));
  EXPECT_NE(js.error().find("/dev/input/no_such_js"), std::string::npos);
  EXPECT_FALSE(js.poll());
}

TEST(TeleopMapping, TheStickDrivesOnlyWithTheDeadmanHeldAndOutsideTheDeadzone) {
  TeleopMappingParams p;
  p.max_speed = 0.4;
  p.turn_share = 0.5;
  p.deadzone = 0.1;
  TeleopMapping m(p);
  JoystickState js;
  js.axes = {0.0, -1.0};  // full forward
  js.buttons.assign(8, false);
  EXPECT_FALSE(m.fromJoystick(js)) << "no deadman: the pad on the desk does not drive";
  js.buttons[4] = true;
  auto c = m.fromJoystick(js);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->left, 0.4);
  EXPECT_DOUBLE_EQ(c->right, 0.4);
  js.axes = {-1.0, 0.0};  // full left: turn on the spot, right belt forward
  c = m.fromJoystick(js);
  EXPECT_DOUBLE_EQ(c->left, -0.2);
  EXPECT_DOUBLE_EQ(c->right, 0.2);
  js.axes = {0.05, -0.08};  // inside the deadzone: standing, but the deadman still commands
  c = m.fromJoystick(js);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->left, 0.0);
  js.axes = {-1.0, -1.0};  // forward and left: clamped to the belts' limit
  c = m.fromJoystick(js);
  EXPECT_DOUBLE_EQ(c->right, 0.4);
  EXPECT_DOUBLE_EQ(c->left, 0.2);
  // Without a deadman button the stick alone drives, and a centred stick commands nothing.
  p.deadman_button = -1;
  TeleopMapping free_stick(p);
  js.buttons.assign(8, false);
  js.axes = {0.0, 0.0};
  EXPECT_FALSE(free_stick.fromJoystick(js));
  js.axes = {0.0, 1.0};
  EXPECT_LT(free_stick.fromJoystick(js)->left, 0.0);
}

TEST(TeleopMapping, KeysAndBadParameters) {
  TeleopMapping m;
  TeleopKeys k;
  EXPECT_EQ(m.fromKeys(k).left, 0.0);
  k.forward = true;
  EXPECT_GT(m.fromKeys(k).left, 0.0);
  EXPECT_EQ(m.fromKeys(k).left, m.fromKeys(k).right);
  k.left = true;
  EXPECT_LT(m.fromKeys(k).left, m.fromKeys(k).right);
  TeleopMappingParams bad;
  bad.max_speed = 0.0;
  EXPECT_THROW(TeleopMapping{bad}, std::invalid_argument);
  bad = TeleopMappingParams{};
  bad.deadzone = 1.0;
  EXPECT_THROW(TeleopMapping{bad}, std::invalid_argument);
}

TEST(LinkMonitor, NamesStreamsNeverHeardOrSilentTooLong) {
  LinkMonitor links;
  links.watch("scan_front", 0.5);
  links.watch("autonomy/state", 1.0);
  auto stale = links.stale(10.0);
  ASSERT_EQ(stale.size(), 2u);
  EXPECT_LT(stale[0].age, 0.0);
  links.heard("scan_front", 10.0);
  links.heard("autonomy/state", 10.0);
  EXPECT_TRUE(links.stale(10.4).empty());
  stale = links.stale(10.7);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].name, "scan_front");
  EXPECT_NEAR(stale[0].age, 0.7, 1e-9);
  links.reset();
  EXPECT_EQ(links.stale(10.7).size(), 2u);
  EXPECT_THROW(links.watch("x", 0.0), std::invalid_argument);
}
