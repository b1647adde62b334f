#!/usr/bin/env python3
"""rostest: the rugbot_operator/Operator panel in rviz under Xvfb. Its joystick is a FIFO the test
writes js_event records into: with the deadman held and the stick forward the panel publishes
teleop commands, the autonomy hands over (TELEOP) and the base gets the operator's speeds; letting
go sends one zero. Then a picture of the whole window."""
import os
import shutil
import struct
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from rugbot_msgs.msg import AutonomyState, TrackCommand
from rugbot_msgs.srv import Screenshot
from std_srvs.srv import Trigger

JS_EVENT_BUTTON, JS_EVENT_AXIS = 0x01, 0x02


def js_event(kind, number, value):
    return struct.pack("IhBB", 0, value, kind, number)  # struct js_event: time, value, type, number


class OperatorPanel(unittest.TestCase):
    def setUp(self):
        self.out = rospy.get_param("~out")
        shutil.rmtree(self.out, ignore_errors=True)
        os.makedirs(self.out)
        self.fifo = os.path.join(self.out, "js0")
        os.mkfifo(self.fifo)
        # O_RDWR never blocks and keeps the FIFO open, so the panel never reads end-of-file.
        self.js = os.open(self.fifo, os.O_RDWR | os.O_NONBLOCK)
        with open(rospy.get_param("~config")) as f:
            config = f.read().replace("Joystick: /dev/input/js0", "Joystick: %s\n    Joystick Enabled: true" % self.fifo)
        self.config = os.path.join(self.out, "panel.rviz")
        with open(self.config, "w") as f:
            f.write(config)
        self.lock = threading.Lock()
        self.teleop, self.cmds, self.state = [], [], None
        rospy.Subscriber("teleop/track_cmd", TrackCommand, lambda m: self._add(self.teleop, m))
        rospy.Subscriber("track_cmd", TrackCommand, lambda m: self._add(self.cmds, m))
        rospy.Subscriber("autonomy/state", AutonomyState, self._on_state)
        self.xvfb = self.rviz = None
        self.start_rviz()

    def _add(self, where, m):
        with self.lock:
            where.append(m)

    def _on_state(self, m):
        with self.lock:
            self.state = m

    def start_rviz(self):
        read_fd, write_fd = os.pipe()
        self.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x1024x24", "+extension", "GLX",
                                      "-noreset", "-nolisten", "tcp"], pass_fds=(write_fd,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        with os.fdopen(read_fd) as r:
            display = ":" + r.readline().strip()
        env = dict(os.environ, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1")
        self.rviz_log = open(os.path.join(self.out, "rviz.log"), "w")
        self.rviz = subprocess.Popen(["rviz", "-d", self.config, "--disable-anti-aliasing", "--no-stereo",
                                      "__name:=operator_rviz"], env=env, stdout=self.rviz_log, stderr=subprocess.STDOUT)

    def tearDown(self):
        for p in (self.rviz, self.xvfb):
            if p is not None and p.poll() is None:
                p.terminate()
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
        os.close(self.js)

    def wait_for(self, condition, what, timeout):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            self.assertIsNone(self.rviz.poll(), "rviz exited; see %s" % self.rviz_log.name)
            time.sleep(0.02)
        self.fail("timed out (%.0f s wall) waiting for %s" % (timeout, what))

    def test_joystick_takes_over_and_letting_go_stops(self):
        self.wait_for(lambda: self.state is not None, "autonomy/state", 60)
        rospy.wait_for_service("autonomy/start", 30)
        self.assertTrue(rospy.ServiceProxy("autonomy/start", Trigger)().success)
        self.wait_for(lambda: self.state.mode != AutonomyState.STOPPED, "the autonomy started", 10)
        # rviz up, its panel subscribed and advertising teleop/track_cmd.
        self.wait_for(lambda: rospy.get_published_topics() and any(
            t == "/teleop/track_cmd" for t, _ in rospy.get_published_topics()), "the panel's teleop publisher", 90)
        self.assertEqual(self.teleop, [], "the panel drove before the joystick asked")
        # Deadman (button 4) held, left stick full forward.
        os.write(self.js, js_event(JS_EVENT_BUTTON, 4, 1) + js_event(JS_EVENT_AXIS, 1, -32767))
        self.wait_for(lambda: self.teleop and self.teleop[-1].left > 0.3, "the panel's teleop command", 10)
        with self.lock:
            first = self.teleop[-1]
        self.assertAlmostEqual(first.left, first.right, places=6)
        self.wait_for(lambda: self.state.mode == AutonomyState.TELEOP, "the autonomy handing over (TELEOP)", 5)
        self.wait_for(lambda: self.cmds and abs(self.cmds[-1].left - first.left) < 1e-6, "the base getting the operator's speeds", 5)
        # Let go of the deadman: one zero, then nothing more.
        os.write(self.js, js_event(JS_EVENT_BUTTON, 4, 0))
        self.wait_for(lambda: self.teleop[-1].left == 0.0 and self.teleop[-1].right == 0.0, "a zero command", 5)
        with self.lock:
            n = len(self.teleop)
        time.sleep(1.0)  # wall: the panel's 10 Hz timer would have sent ten more
        with self.lock:
            self.assertEqual(len(self.teleop), n, "the panel kept publishing after the operator let go")
        # A picture of the whole window, panel included, for people to look at.
        rospy.wait_for_service("/operator_rviz/screenshot", 30)
        path = os.path.join(self.out, "operator_panel.png")
        r = rospy.ServiceProxy("/operator_rviz/screenshot", Screenshot)(path, ["RobotModel"], 60.0, True)
        self.assertTrue(r.success, r.message)
        self.assertTrue(os.path.getsize(path) > 10000)
        rospy.loginfo("operator panel: %s", path)


if __name__ == "__main__":
    rospy.init_node("operator_panel_check")
    rostest.rosrun("rugbot_scenarios", "operator_panel", OperatorPanel, sys.argv)
