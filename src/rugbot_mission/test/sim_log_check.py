#!/usr/bin/env python3
"""rostest: the simulated SLAM log of sim_log.test. Once the recorder has written its relations:
the bag has /scan (682 beams over 240 deg), /odom and one /tf_static transform from odometry's
child frame to the laser's; the SLAM offline (slam_offline) reads it, finds the laser's mount and
scores every relation within 5 cm, and odometry alone within 10 cm."""
import os
import re
import subprocess
import time
import unittest

import rosbag
import rosnode
import rospy
import rostest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))))


def slam_offline(bag, relations, out, *extra):
    """The offline SLAM's translation error [m] over the relations, and its whole output."""
    binary = os.path.join(ROOT, "devel", "lib", "rugbot_mapping", "slam_offline")
    text = subprocess.run([binary, bag, out, "--relations", relations] + list(extra), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, timeout=120).stdout
    m = re.search(r"relation errors \((\d+) relations, (\d+) without poses\): translation ([0-9.]+)", text)
    if m is None:
        raise AssertionError("slam_offline scored no relations:\n" + text)
    return int(m.group(1)), int(m.group(2)), float(m.group(3)), text


class SimLog(unittest.TestCase):
    def test_the_log_reads_as_a_real_one_and_scores(self):
        bag, relations, out = (rospy.get_param("~" + k) for k in ("bag", "relations", "out"))
        deadline, seen, started = time.monotonic() + 150.0, False, time.time() - 5.0

        def written():  # by this run's recorder, which writes it last, after closing the bag
            return os.path.exists(relations) and os.path.getmtime(relations) > started
        while not written():
            self.assertLess(time.monotonic(), deadline, "no relations written (the route was not driven?)")
            self.assertFalse(rospy.is_shutdown())
            alive = rosnode.rosnode_ping("/sim_log_recorder", max_count=1)
            self.assertFalse(seen and not alive and not written(),
                             "the recorder exited without its relations (see its log)")
            seen = seen or alive
            time.sleep(0.5)
        with rosbag.Bag(bag) as b:
            info = b.get_type_and_topic_info().topics
            self.assertEqual(set(info), {"/scan", "/odom", "/tf_static"})
            self.assertGreater(info["/scan"].message_count, 150)  # about 25 sim s at 10 Hz
            self.assertEqual(info["/tf_static"].message_count, 1)
            _, scan, _ = next(b.read_messages(topics=["/scan"]))
            _, tf, _ = next(b.read_messages(topics=["/tf_static"]))
        self.assertEqual(len(scan.ranges), 682)
        self.assertAlmostEqual(scan.angle_max - scan.angle_min, 4.18879, places=3)
        mount = tf.transforms[0]
        self.assertEqual(mount.child_frame_id, scan.header.frame_id)
        self.assertGreater(mount.transform.translation.x, 0.1)  # urdf: the laser 0.2 m ahead of base_link

        n, missing, slam, text = slam_offline(bag, relations, os.path.join(out, "slam"))
        self.assertGreater(n, 30)
        self.assertEqual(missing, 0, "relations whose stamps are no scan's:\n" + text)
        self.assertIn("laser at 0.2", text)
        _, _, odometry, _ = slam_offline(bag, relations, os.path.join(out, "odometry"), "--odometry-only")
        print("sim_log: %d relations, SLAM %.4f m, odometry alone %.4f m" % (n, slam, odometry))
        # Relations at the wrong stamps or of the wrong frame score both far off. On 12 m the
        # odometry is nearly as good as the SLAM (0.018 against 0.020 m once), so neither is
        # held to beat the other here; the long logs of scripts/sim-logs tell them apart.
        self.assertLess(slam, 0.05)
        self.assertLess(odometry, 0.1)


if __name__ == "__main__":
    rospy.init_node("sim_log_check")
    rostest.rosrun("rugbot_mission", "sim_log", SimLog)
