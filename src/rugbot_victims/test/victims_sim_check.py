#!/usr/bin/env python3
"""rostest: standing in the yellow arena, the robot reports the victim it sees within 0.5 m of
its true place (~expect: victim), or nothing at all when it faces the heater decoy (~expect:
decoy). True places come from sim/victims (world frame), moved into odom (the tracker's frame)
with the robot's true pose and its odometry at the same moment."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rugbot_msgs.msg import SimVictimArray, VictimArray

WALL_TIMEOUT = 60.0


class VictimsInSim(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.victims = None
        self.truth = None
        self.pose = None
        self.odom = None
        self.subs = [rospy.Subscriber("victims", VictimArray, self._keep("victims")),
                     rospy.Subscriber("sim/victims", SimVictimArray, self._keep("truth")),
                     rospy.Subscriber("sim/ground_truth", Odometry, self._keep("pose")),
                     rospy.Subscriber("odom", Odometry, self._keep("odom"))]

    def tearDown(self):
        for s in self.subs:
            s.unregister()

    def _keep(self, name):
        def cb(m):
            with self.lock:
                setattr(self, name, m)
        return cb

    @staticmethod
    def planar(odometry):
        p, q = odometry.pose.pose.position, odometry.pose.pose.orientation
        return p.x, p.y, math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))

    def to_odom(self, p):
        """A world point in odom: through the robot, which is at `pose` in the world and `odom` in odom."""
        wx, wy, wyaw = self.planar(self.pose)
        ox, oy, oyaw = self.planar(self.odom)
        dx, dy = p.x - wx, p.y - wy
        bx, by = math.cos(wyaw) * dx + math.sin(wyaw) * dy, -math.sin(wyaw) * dx + math.cos(wyaw) * dy
        return ox + math.cos(oyaw) * bx - math.sin(oyaw) * by, oy + math.sin(oyaw) * bx + math.cos(oyaw) * by

    def sim_wait(self, seconds):
        end = None
        deadline = time.time() + WALL_TIMEOUT
        while time.time() < deadline and not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            if now > 0 and end is None:
                end = now + seconds
            if end is not None and now >= end:
                return
            time.sleep(0.02)
        self.fail("sim time did not advance")

    def test_scenario(self):
        expect = rospy.get_param("~expect")
        self.sim_wait(12.0)  # a still robot: motion needs 1.6 s, thermal one frame; CO2 builds up
        with self.lock:
            victims = list(self.victims.victims) if self.victims else []
            truth = self.truth
        self.assertIsNotNone(truth, "no sim/victims")
        self.assertIsNotNone(self.pose and self.odom, "no ground truth or odometry")
        for v in victims:
            rospy.loginfo("victims_sim: #%d at (%.2f, %.2f) odom, motion %.2f thermal %.2f co2 %.2f, %d detections, %.1f C",
                          v.id, v.position.x, v.position.y, v.motion_evidence, v.thermal_evidence, v.co2_evidence,
                          v.detections, v.temperature)
        if expect == "decoy":
            self.assertEqual(victims, [], "the heater decoy was reported as a victim")
            return
        # The true victim nearest the robot is the one it faces.
        targets = sorted((math.hypot(*self.to_odom(t.position)), self.to_odom(t.position))
                         for t in truth.victims)
        _, (tx, ty) = targets[0]
        self.assertEqual(len(victims), 1, "one victim in view, %d reported" % len(victims))
        v = victims[0]
        error = math.hypot(v.position.x - tx, v.position.y - ty)
        rospy.loginfo("victims_sim: victim reported %.2f m from its true place", error)
        self.assertLess(error, rospy.get_param("~max_error", 0.5))
        self.assertEqual(v.id, 1)
        self.assertGreater(v.thermal_evidence, 0.5)
        if rospy.get_param("~moving", False):
            self.assertGreater(v.motion_evidence, 0.5, "a moving victim the motion detector missed")
        if rospy.get_param("~co2", False):
            self.assertGreater(v.co2_evidence, 0.0, "CO2 near a breathing victim did not count")
        report = os.path.join(rospy.get_param("~report"), "victims.md")
        with open(report) as f:
            text = f.read()
        self.assertIn("| 1 | pending |", text)


if __name__ == "__main__":
    rospy.init_node("victims_sim_check")
    rostest.rosrun("rugbot_victims", "victims_sim", VictimsInSim, sys.argv)
