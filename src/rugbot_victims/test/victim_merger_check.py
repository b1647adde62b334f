#!/usr/bin/env python3
"""rostest: the merged victim list of two robots' trackers, and the operator's answer on it. A
victim both robots saw is one merged victim; Confirm on it reaches both trackers, and the merged
list shows it confirmed. A victim only one robot saw is confirmed at that robot only; an unknown
id is refused with a message."""
import threading
import time
import unittest

import rospy
import rostest
from rugbot_msgs.msg import Victim, VictimArray, VictimDetection
from rugbot_msgs.srv import ConfirmVictim


def detection(frame, x, y):
    d = VictimDetection()
    d.header.frame_id = frame
    d.header.stamp = rospy.Time.now()
    d.source = VictimDetection.THERMAL
    d.has_position = True
    d.position.x, d.position.y = x, y
    d.confidence = 0.6
    d.temperature = 36.5
    return d


class MergerConfirm(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.lists = {}
        self.subs = [rospy.Subscriber(topic, VictimArray, self.keep(topic))
                     for topic in ("/victims", "/robot1/victims", "/robot2/victims")]

    def keep(self, topic):
        def cb(msg):
            with self.lock:
                self.lists[topic] = msg
        return cb

    def wait_for(self, what, condition, timeout=20.0):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if condition(self.lists):
                    return
            time.sleep(0.05)
        with self.lock:
            self.fail("%s: not within %.0f s; the lists: %s" % (what, timeout, {
                k: [(v.id, v.state, round(v.position.x, 2), round(v.position.y, 2)) for v in m.victims]
                for k, m in self.lists.items()}))

    def test_confirm_on_the_merged_list_reaches_each_robot_that_saw_it(self):
        pubs = {r: rospy.Publisher("/%s/victim_detections" % r, VictimDetection, queue_size=10) for r in ("robot1", "robot2")}
        end = time.time() + 20
        while time.time() < end and any(p.get_num_connections() == 0 for p in pubs.values()):
            time.sleep(0.05)
        # robot2's map is 2 m east, turned 90 deg: world = (2 - y_r2, x_r2). robot1 puts the victim at
        # world (1.0, 1.0), robot2 at (0.95, 1.1); robot1 also sees one at world (-3, 0).
        # Twice each: a tracker numbers a place at its second detection (min_detections).
        for _ in range(2):
            pubs["robot1"].publish(detection("robot1/map", 1.0, 1.0))
            pubs["robot1"].publish(detection("robot1/map", -3.0, 0.0))
            pubs["robot2"].publish(detection("robot2/map", 1.1, 1.05))
        # Two merged victims, the first at the mean of both robots' places (0.975, 1.05). robot1's
        # list alone also makes two, with the first at (1.0, 1.0): wait for robot2's to join.
        def joined(v):
            return abs(v.position.x - 0.975) < 0.01 and abs(v.position.y - 1.05) < 0.01
        self.wait_for("two merged victims, the first from both robots", lambda l: "/victims" in l and len(
            l["/victims"].victims) == 2 and any(joined(v) for v in l["/victims"].victims))
        with self.lock:
            merged = self.lists["/victims"].victims
        both = next(v for v in merged if joined(v))
        alone = next(v for v in merged if v.id != both.id)
        self.assertAlmostEqual(alone.position.x, -3.0, delta=1e-6)

        rospy.wait_for_service("/victims/confirm", 10)
        confirm = rospy.ServiceProxy("/victims/confirm", ConfirmVictim)
        r = confirm(id=both.id, accept=True)
        self.assertTrue(r.success, r.message)
        self.assertIn("robot1", r.message)
        self.assertIn("robot2", r.message)
        self.wait_for("both robots' victims and the merged one confirmed", lambda l: all(
            any(v.state == Victim.CONFIRMED for v in l[t].victims) for t in ("/robot1/victims", "/robot2/victims"))
            and any(v.id == both.id and v.state == Victim.CONFIRMED for v in l["/victims"].victims))

        r = confirm(id=alone.id, accept=False)
        self.assertTrue(r.success, r.message)
        self.assertNotIn("robot2", r.message)
        self.wait_for("the victim only robot1 saw rejected at robot1", lambda l: any(
            v.state == Victim.DISCARDED for v in l["/robot1/victims"].victims)
            and any(v.id == alone.id and v.state == Victim.DISCARDED for v in l["/victims"].victims))
        with self.lock:
            self.assertEqual([v.state for v in self.lists["/robot2/victims"].victims], [Victim.CONFIRMED])

        r = confirm(id=7, accept=True)
        self.assertFalse(r.success)
        self.assertIn("no merged victim 7", r.message)


if __name__ == "__main__":
    rospy.init_node("victim_merger_check")
    rostest.rosrun("rugbot_victims", "victim_merger_confirm", MergerConfirm)
