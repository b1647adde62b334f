#!/usr/bin/env python3
"""rostest: the Cube driver nodelet against cube_emulator over a real pty.

Commanded speeds come back as odometry; the base is at zero within 0.52 s of the last command
(also with /clock frozen: ~frozen_clock); killing and restarting the emulator 20 times is
reported each time within 1 s and recovered. The emulator prints "stopped T" with T on
CLOCK_MONOTONIC, the clock time.monotonic() reads, so the deadman is timed end to end.
"""
import os
import subprocess
import sys
import threading
import time
import unittest

import rosgraph_msgs.msg
import roslib.packages
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from rugbot_msgs.msg import TrackCommand

WALL_TIMEOUT = 10.0


def emulator_binary():
    for d in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(d, "lib", "rugbot_driver", "cube_emulator")
        if os.path.exists(path):
            return path
    raise RuntimeError("cube_emulator not found on CMAKE_PREFIX_PATH")


class Emulator:
    def __init__(self, link):
        self.proc = subprocess.Popen([emulator_binary(), "--link", link, "--events"], stdout=subprocess.PIPE,
                                     text=True, bufsize=1)
        self.stops = []
        self.lock = threading.Lock()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            parts = line.split()
            if len(parts) == 2 and parts[0] == "stopped":
                with self.lock:
                    self.stops.append(float(parts[1]))

    def kill(self):
        self.proc.kill()
        self.proc.wait()


class CubeDriver(unittest.TestCase):
    def setUp(self):
        self.link = rospy.get_param("~link")
        self.lock = threading.Lock()
        self.odom = None
        self.losses = []     # monotonic times of "no Cube" errors
        self.connects = []   # monotonic times of "connected" infos
        self.diagnostics = None
        self.fatals = []
        self.subs = [
            rospy.Subscriber("odom", Odometry, self._keep_odom),
            rospy.Subscriber("/rosout", Log, self._log),
            rospy.Subscriber("/diagnostics", DiagnosticArray, self._diag),
        ]
        self.cmd = rospy.Publisher("track_cmd", TrackCommand, queue_size=1)
        if rospy.get_param("~frozen_clock", False):
            clock = rospy.Publisher("/clock", rosgraph_msgs.msg.Clock, queue_size=1, latch=True)
            clock.publish(rosgraph_msgs.msg.Clock(clock=rospy.Time(100, 0)))
        self.emulator = Emulator(self.link)

    def tearDown(self):
        self.emulator.kill()
        for s in self.subs:
            s.unregister()

    def _keep_odom(self, m):
        with self.lock:
            self.odom = m

    def _log(self, m):
        now = time.monotonic()
        with self.lock:
            if "cube: no Cube on" in m.msg:
                self.losses.append(now)
            elif "cube: connected to" in m.msg:
                self.connects.append(now)
            if m.level == Log.FATAL:
                self.fatals.append(m.msg)

    def _diag(self, m):
        with self.lock:
            self.diagnostics = m.status[0]

    def wait_for(self, condition, what, timeout=WALL_TIMEOUT):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.005)
        self.fail("timed out waiting for " + what)

    def drive(self, speed, seconds):
        end = time.monotonic() + seconds
        last = None
        while time.monotonic() < end:
            self.cmd.publish(TrackCommand(left=speed, right=speed))
            last = time.monotonic()
            time.sleep(0.02)
        return last

    def test_driver(self):
        # A second driver with a baud that is no serial speed is refused with a clear message,
        # and the manager (with the good driver in it) lives on.
        loader = subprocess.Popen([roslib.packages.find_node("nodelet", "nodelet")[0], "load", "rugbot_driver/cube",
                                   "manager", "__name:=cube_bad", "_port:=" + self.link, "_baud:=12345"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            self.wait_for(lambda: any("~baud 12345 is not a serial speed" in f for f in self.fatals),
                          "the bad baud refused")
        finally:
            loader.terminate()
            loader.wait()
        self.wait_for(lambda: self.odom is not None, "odometry from the driver")
        self.wait_for(lambda: self.cmd.get_num_connections() > 0, "the driver to subscribe to track_cmd")
        # Commanded speeds come back as odometry.
        self.drive(0.3, 1.0)
        with self.lock:
            self.assertAlmostEqual(self.odom.twist.twist.linear.x, 0.3, delta=0.02)
        # The deadman: the base stops within 0.52 s of the last command (steady clock).
        last = self.drive(0.3, 0.3)
        self.wait_for(lambda: self.emulator.stops and self.emulator.stops[-1] > last, "the base to stop", 3.0)
        delay = self.emulator.stops[-1] - last
        rospy.loginfo("cube: base at zero %.3f s after the last command", delay)
        self.assertLess(delay, 0.52)
        self.assertGreater(delay, 0.45)
        self.wait_for(lambda: self.diagnostics is not None and self.diagnostics.level == DiagnosticStatus.OK,
                      "diagnostics OK")
        # Kill and restart the emulator 20 times.
        worst_report, worst_recover = 0.0, 0.0
        for i in range(20):
            with self.lock:
                losses, connects = len(self.losses), len(self.connects)
            killed = time.monotonic()
            self.emulator.kill()
            self.wait_for(lambda: len(self.losses) > losses, "round %d: the loss reported" % i, 2.0)
            worst_report = max(worst_report, self.losses[losses] - killed)
            self.emulator = Emulator(self.link)
            restarted = time.monotonic()
            self.wait_for(lambda: len(self.connects) > connects, "round %d: reconnected" % i, 5.0)
            worst_recover = max(worst_recover, self.connects[connects] - restarted)
            with self.lock:
                self.odom = None
            self.drive(0.2, 0.3)
            self.wait_for(lambda: self.odom is not None and abs(self.odom.twist.twist.linear.x - 0.2) < 0.03,
                          "round %d: driving again" % i, 3.0)
        rospy.loginfo("cube: 20 restarts, loss reported after at most %.3f s, reconnected after at most %.3f s",
                      worst_report, worst_recover)
        self.assertLess(worst_report, 1.0)


if __name__ == "__main__":
    rospy.init_node("cube_driver_check")
    rostest.rosrun("rugbot_driver", "cube_driver", CubeDriver, sys.argv)
