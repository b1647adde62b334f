#!/usr/bin/env python3
"""rostest: a team mission's bag holds both robots, and either robot replays from it alone. It runs
a short two-robot mission of the run command (scripts/run-main ROBOTS=2, its own ROS master),
checks that mission.bag holds each robot's sensor topics under its namespace, then replays robot2
from it (launch/replay.launch robot:=robot2, on another master of its own) and checks that the
replayed SLAM maps what the mission's robot2 mapped, in robot2's own frames."""
import os
import socket
import subprocess
import unittest

import numpy as np
import rosbag
import rospy
import rostest

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
TOPICS = ("scan_front", "scan_down", "imu/data", "odom", "camera/image_raw", "thermal/image_raw", "sim/ground_truth")


def free_cells(folder):
    """The free cells of a saved map (map.pgm, map_saver's 254) as a boolean grid, row 0 at the
    bottom, and the map.yaml's resolution and origin."""
    import yaml
    from PIL import Image
    with open(os.path.join(folder, "map.yaml")) as f:
        meta = yaml.safe_load(f)
    with Image.open(os.path.join(folder, "map.pgm")) as img:
        return np.asarray(img)[::-1] == 254, meta["resolution"], meta["origin"][:2]


def overlap(a, b):
    """Intersection over union of the free cells of two saved maps of one frame and resolution."""
    (fa, res, oa), (fb, res_b, ob) = a, b
    assert abs(res - res_b) < 1e-9, "two resolutions"
    # b's cell (0, 0) in a's cells; both grids on one canvas that holds them.
    di, dj = int(round((ob[0] - oa[0]) / res)), int(round((ob[1] - oa[1]) / res))
    lo_i, lo_j = min(0, di), min(0, dj)
    hi_i, hi_j = max(fa.shape[1], di + fb.shape[1]), max(fa.shape[0], dj + fb.shape[0])
    ca = np.zeros((hi_j - lo_j, hi_i - lo_i), bool)
    cb = np.zeros_like(ca)
    ca[-lo_j:-lo_j + fa.shape[0], -lo_i:-lo_i + fa.shape[1]] = fa
    cb[dj - lo_j:dj - lo_j + fb.shape[0], di - lo_i:di - lo_i + fb.shape[1]] = fb
    return (ca & cb).sum() / float((ca | cb).sum())


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class TwoRobotReplayTest(unittest.TestCase):
    def test_a_team_bag_replays_one_robot(self):
        out = rospy.get_param("~out")
        seconds = float(rospy.get_param("~seconds", 40))
        os.makedirs(out, exist_ok=True)
        # The team site's two start corners, as scripts/team-vs-alone runs the team.
        env = dict(os.environ, OUT=os.path.join(out, "team"), ROBOTS="2", MINUTES=str(seconds / 60.0), SPEED="1",
                   RECORD="1", SCREENSHOTS="0", WORLD=os.path.join(ROOT, "worlds", "team_site.world"),
                   START="-23.3 -2.3 0", START2="23.3 -2.3 3.14159")
        with open(os.path.join(out, "team.log"), "w") as log:
            rc = subprocess.call([os.path.join(ROOT, "scripts", "run-main")], env=env, stdout=log, stderr=subprocess.STDOUT)
        self.assertEqual(rc, 0, "the team mission failed (see %s)" % os.path.join(out, "team.log"))
        bag_path = os.path.join(out, "team", "mission.bag")
        self.assertTrue(os.path.exists(bag_path), "the team mission left no bag")
        with rosbag.Bag(bag_path) as bag:
            # rosbag keeps a relative name as given (robot1/scan_front); either way, one name.
            info = {"/" + t.lstrip("/"): v for t, v in bag.get_type_and_topic_info().topics.items()}
            start, end = bag.get_start_time(), bag.get_end_time()
        for robot in ("robot1", "robot2"):
            for t in TOPICS:
                topic = "/%s/%s" % (robot, t)
                self.assertIn(topic, info, "the bag lacks " + topic)
            # The front laser at 10 Hz over most of the mission.
            self.assertGreater(info["/%s/scan_front" % robot].message_count, 5.0 * seconds, robot)
        for topic in ("/tf", "/tf_static", "/sim/victims"):
            self.assertIn(topic, info)
        self.assertNotIn("/scan_front", info, "a team's topics are each under its robot's namespace")
        rospy.loginfo("two_robot_replay: %s, %.0f s, %d topics", bag_path, end - start, len(info))

        # Robot2 alone from the team's bag, on a master of its own.
        saved = os.path.join(out, "replay_robot2")
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_HOME=os.path.join(out, "replay_home"),
                   ROS_LOG_DIR=os.path.join(out, "replay_home", "log"))
        with open(os.path.join(out, "replay.log"), "w") as log:
            rc = subprocess.call(["roslaunch", "-p", str(port), os.path.join(ROOT, "launch", "replay.launch"),
                                  "bag:=" + bag_path, "robot:=robot2", "exit_at_end:=true", "save:=" + saved,
                                  "victims_report:=" + os.path.join(out, "replay_victims")],
                                 env=env, stdout=log, stderr=subprocess.STDOUT, timeout=4 * seconds + 120)
        self.assertTrue(os.path.exists(os.path.join(saved, "map.pgm")), "the replay saved no map (roslaunch exit %d; see %s)" % (
            rc, os.path.join(out, "replay.log")))
        then = free_cells(os.path.join(out, "team", "robot2"))
        now = free_cells(saved)
        self.assertGreater(then[0].sum(), 1000, "the mission's robot2 mapped its start")
        # Both are robot2/map grids; one SLAM run on the recorded scans again need not match cell
        # for cell (the mission's ran under load, beside robot1's).
        iou = overlap(then, now)
        rospy.loginfo("two_robot_replay: free cells %d then, %d replayed, overlap %.2f", then[0].sum(), now[0].sum(), iou)
        self.assertGreater(iou, 0.7, "the replayed robot2 maps what the mission's robot2 mapped")

if __name__ == "__main__":
    rospy.init_node("two_robot_replay_check")
    rostest.rosrun("rugbot_scenarios", "two_robot_replay", TwoRobotReplayTest)
