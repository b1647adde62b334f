#!/usr/bin/env python3
"""rostest: a whole mission (rugbot_mission/mission) and its scorecard's goals. The mission ends
early once every victim is found and the coverage goal is met."""
import os
import unittest

import numpy as np
import rospy
import rostest

from rugbot_mission import scorecard
from rugbot_mission.mission import Mission


class MissionTest(unittest.TestCase):
    def test_mission(self):
        card = Mission().run()
        text = scorecard.summary(card)
        rospy.loginfo("\n%s", text)
        v = card["victims"]
        self.assertGreaterEqual(v["found"], 3, "victims found within %.1f m:\n%s" % (v["within_m"], text))
        self.assertGreaterEqual(card["coverage"]["final"], 0.8, text)
        self.assertEqual(card["falls"], 0, "\n".join(card["events"]))
        self.assertEqual(card["collisions"], 0, "\n".join(card["events"]))
        self.assertLessEqual(card["sim_time_s"], 601.0)
        self.check_screenshot(os.path.join(rospy.get_param("~out"), "screenshots", "final.png"))

    def check_screenshot(self, path):
        """The final rviz picture (top-down, rviz/mission.rviz) shows the map and a victim with its
        number: the map's grey free cells and black walls, a confirmed victim's yellow sphere, and
        its white label beside it."""
        from PIL import Image
        self.assertTrue(os.path.exists(path), "no final screenshot at " + path)
        img = np.asarray(Image.open(path).convert("RGB")).astype(int)
        r, g, b = img[..., 0], img[..., 1], img[..., 2]
        grey = (abs(r - g) < 8) & (abs(g - b) < 8)
        free = grey & (r > 150) & (r < 215)
        wall = grey & (r < 35)
        yellow = (r > 200) & (g > 160) & (b < 100) & (r - b > 120)
        white = (r > 225) & (g > 225) & (b > 180)  # the label, blended a little with the sphere
        rospy.loginfo("screenshot: free %.3f, walls %.3f, yellow %d px, white %d px", free.mean(), wall.mean(),
                      yellow.sum(), white.sum())
        self.assertGreater(free.mean(), 0.10, "the map's free cells")
        self.assertGreater(wall.mean(), 0.01, "the map's walls")
        self.assertGreater(yellow.sum(), 40, "a confirmed victim's sphere")
        # A label: white pixels within 25 px of yellow ones.
        ys, xs = np.nonzero(yellow)
        near = 0
        for y, x in zip(ys[::10], xs[::10]):
            near += white[max(0, y - 25):y + 25, max(0, x - 25):x + 25].sum()
        self.assertGreater(near, 0, "a victim's number beside its sphere")


if __name__ == "__main__":
    rospy.init_node("mission_check")
    rostest.rosrun("rugbot_scenarios", "mission", MissionTest)
