#!/usr/bin/env python3
"""rostest: a whole mission (rugbot_mission/mission) and its scorecard's goals. The mission ends
early once every victim is found and the coverage goal is met."""
import os
import unittest

import rospy
import rostest
from screenshot_check import check_screenshot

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
        check_screenshot(self, os.path.join(rospy.get_param("~out"), "screenshots", "final.png"))


if __name__ == "__main__":
    rospy.init_node("mission_check")
    rostest.rosrun("rugbot_scenarios", "mission", MissionTest)
