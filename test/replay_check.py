#!/usr/bin/env python3
"""rostest: a bag replayed through perception, mapping and victims gives the expected map and
victims (test/data/replay_expected/, written by ~record_expected). Waits on the bag's clock, with
wall-clock bounds."""
import os
import sys
import threading
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from rugbot_msgs.msg import Situation, VictimArray
from rugbot_msgs.srv import SaveMap

VICTIM_TOLERANCE = 0.01  # [m]


def read_pgm(path):
    """(width, height, pixels) of a PGM."""
    from PIL import Image
    with Image.open(path) as img:
        return img.width, img.height, img.tobytes()


class Replay(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.victims = None
        self.situations = 0
        rospy.Subscriber("victims", VictimArray, self._on_victims)
        rospy.Subscriber("situation", Situation, self._on_situation)

    def _on_victims(self, m):
        with self.lock:
            self.victims = m

    def _on_situation(self, m):
        with self.lock:
            self.situations += 1

    def test_replay(self):
        with rosbag.Bag(rospy.get_param("~bag")) as bag:
            end = bag.get_end_time()
            scans = bag.get_message_count("scan_front")
        expected = rospy.get_param("~expected")
        out = rospy.get_param("~out")
        # The bag's clock past its end stops; a little before is the last moment it is sure to run.
        deadline = time.time() + 90.0
        while not rospy.is_shutdown() and rospy.Time.now().to_sec() < end - 0.05 and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreaterEqual(rospy.Time.now().to_sec(), end - 0.05, "the bag did not play to its end")
        time.sleep(2.0)  # wall time: the last messages through every nodelet (the clock has stopped)
        rospy.wait_for_service("slam/save", 10)
        folder = os.path.join(out, "slam")
        r = rospy.ServiceProxy("slam/save", SaveMap)(path=folder)
        self.assertTrue(r.success, r.message)
        with self.lock:
            victims = sorted((v.id, round(v.position.x, 4), round(v.position.y, 4)) for v in self.victims.victims) \
                if self.victims else []
            situations = self.situations
        rospy.loginfo("replay: %d scans in the bag, %d Situations, victims %s", scans, situations, victims)
        self.assertGreater(situations, 0.8 * scans, "perception ran on the bag's scans")
        self.assertTrue(victims, "the victim in the bag was found")
        map_now = read_pgm(os.path.join(folder, "map.pgm"))
        if rospy.get_param("~record_expected", False):
            os.makedirs(expected, exist_ok=True)
            with open(os.path.join(folder, "map.pgm"), "rb") as src, open(os.path.join(expected, "map.pgm"), "wb") as dst:
                dst.write(src.read())
            with open(os.path.join(expected, "victims.yaml"), "w") as f:
                yaml.safe_dump({"victims": [{"id": i, "x": x, "y": y} for i, x, y in victims]}, f)
            rospy.logwarn("replay: expected outputs rewritten in %s", expected)
            return
        map_then = read_pgm(os.path.join(expected, "map.pgm"))
        self.assertEqual(map_now[:2], map_then[:2], "the map's size")
        differ = sum(1 for a, b in zip(map_now[2], map_then[2]) if a != b)
        self.assertEqual(differ, 0, "%d of %d map cells differ from the expected map" % (differ, len(map_now[2])))
        with open(os.path.join(expected, "victims.yaml")) as f:
            then = [(v["id"], v["x"], v["y"]) for v in yaml.safe_load(f)["victims"]]
        self.assertEqual([v[0] for v in victims], [v[0] for v in then], "the victims' ids")
        for (i, x, y), (_, ex, ey) in zip(victims, then):
            self.assertLess(max(abs(x - ex), abs(y - ey)), VICTIM_TOLERANCE, "victim %d at (%.4f, %.4f), expected (%.4f, %.4f)" % (i, x, y, ex, ey))


if __name__ == "__main__":
    rospy.init_node("replay_check")
    rostest.rosrun("rugbot_scenarios", "replay", Replay, sys.argv)
