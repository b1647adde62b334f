#!/usr/bin/env python3
"""rostest: in hardware-in-the-loop mode the simulated robot follows track_cmd sent to the Cube
driver: forward, a turn on the spot, and a stop by the deadman; the driver's odometry agrees
with the simulator's ground truth."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rugbot_msgs.msg import TrackCommand

WALL_TIMEOUT = 60.0


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class CubeHil(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth = None
        self.odom = None
        self.subs = [rospy.Subscriber("sim/ground_truth", Odometry, self._keep("truth")),
                     rospy.Subscriber("odom", Odometry, self._keep("odom"))]
        self.pub = rospy.Publisher("track_cmd", TrackCommand, queue_size=1)

    def tearDown(self):
        for s in self.subs:
            s.unregister()

    def _keep(self, name):
        def cb(m):
            with self.lock:
                setattr(self, name, m)
        return cb

    def wait_for(self, condition, what):
        end = time.time() + WALL_TIMEOUT
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.01)
        self.fail("timed out waiting for " + what)

    def drive(self, left, right, sim_seconds):
        """Commands at 20 Hz (wall) for sim_seconds of sim time."""
        end = rospy.Time.now().to_sec() + sim_seconds
        while rospy.Time.now().to_sec() < end and not rospy.is_shutdown():
            self.pub.publish(TrackCommand(left=left, right=right))
            time.sleep(0.05)

    def snapshot(self):
        with self.lock:
            t, o = self.truth, self.odom
        return (t.pose.pose.position.x, t.pose.pose.position.y, yaw_of(t.pose.pose.orientation),
                o.pose.pose.position.x, yaw_of(o.pose.pose.orientation))

    def test_follows_commands(self):
        self.wait_for(lambda: self.truth is not None and self.odom is not None,
                      "ground truth and the Cube driver's odometry")
        # rospy drops what a publisher sends before the subscriber has connected; on a loaded
        # machine that took the first second of the drive (CI measured 0.25 m instead of 0.53 m).
        self.wait_for(lambda: self.pub.get_num_connections() > 0, "the Cube driver to subscribe to track_cmd")
        # Up to speed first: how long that takes from a cold start depends on the machine (CI once
        # measured 0.25-0.31 m in the first 2 s where this machine gives 0.53 m), so it gets a
        # bound of its own, and the distance is measured at speed.
        # The speed must hold for 0.5 s (sim): a body settling after its spawn can move faster than
        # that for a moment, and once such a moment let the 2 s drive begin from a standstill
        # (0.18 m travelled, the test ending at sim time 3.3 s).
        t_start = rospy.Time.now().to_sec()
        end = t_start + 5.0
        fast_since = None
        while rospy.Time.now().to_sec() < end and not rospy.is_shutdown():
            self.pub.publish(TrackCommand(left=0.3, right=0.3))
            with self.lock:
                speed = math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)
            now = rospy.Time.now().to_sec()
            fast_since = (fast_since or now) if speed > 0.25 else None
            if fast_since is not None and now - fast_since >= 0.5:
                break
            time.sleep(0.05)
        rospy.loginfo("hil: at 0.25 m/s for 0.5 s after %.2f s (sim)", rospy.Time.now().to_sec() - t_start)
        self.assertTrue(fast_since is not None and speed > 0.25,
                        "the robot did not follow track_cmd within 5 s (sim): %.2f m/s" % speed)
        x0, y0, yaw0, ox0, oyaw0 = self.snapshot()
        self.drive(0.3, 0.3, 2.0)
        x1, y1, yaw1, ox1, oyaw1 = self.snapshot()
        travelled = math.hypot(x1 - x0, y1 - y0)
        rospy.loginfo("hil: forward 0.3 m/s for 2 s: ground truth %.3f m, driver odometry %.3f m", travelled, ox1 - ox0)
        self.assertGreater(travelled, 0.5)   # 0.6 m at speed, less the lag of the line
        self.assertLess(travelled, 0.7)
        self.assertAlmostEqual(ox1 - ox0, travelled, delta=0.05)
        self.drive(-0.25, 0.25, 2.0)
        _, _, yaw2, _, oyaw2 = self.snapshot()
        turned = math.remainder(yaw2 - yaw1, 2 * math.pi)
        odom_turned = math.remainder(oyaw2 - oyaw1, 2 * math.pi)
        rospy.loginfo("hil: turn for 2 s: ground truth %.2f rad, driver odometry %.2f rad", turned, odom_turned)
        self.assertGreater(turned, 0.5)  # counter-clockwise, skid-steer slip allowed
        self.assertAlmostEqual(odom_turned, turned, delta=0.1)  # the gyro's heading
        # No more commands: the deadmen stop the robot.
        stop = rospy.Time.now().to_sec() + 1.5
        self.wait_for(lambda: rospy.Time.now().to_sec() > stop, "1.5 s of sim time")
        with self.lock:
            speed = math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)
            spin = abs(self.truth.twist.twist.angular.z)
        self.assertLess(speed, 0.02)
        self.assertLess(spin, 0.05)


if __name__ == "__main__":
    rospy.init_node("cube_hil_check")
    rostest.rosrun("rugbot_driver", "cube_hil", CubeHil, sys.argv)
