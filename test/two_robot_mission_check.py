#!/usr/bin/env python3
"""rostest: a two-robot mission (rugbot_mission/team) and the team's goals: more victims found
together than by either robot alone, none counted twice, no fall, no collision."""
import os
import unittest

import rospy
import rostest
from screenshot_check import check_screenshot

from rugbot_mission import scorecard
from rugbot_mission.team import TeamMission


class TwoRobotMissionTest(unittest.TestCase):
    def test_two_robot_mission(self):
        card = TeamMission(rospy.get_param("~robots")).run()
        text = scorecard.team_summary(card)
        rospy.loginfo("\n%s", text)
        v = card["victims"]
        self.assertGreater(v["found"], max(v["found_by_robot"].values()), "the team found no more than one robot:\n" + text)
        self.assertEqual(v["duplicates"], 0, "a victim both robots saw is in the merged list twice:\n" + text)
        self.assertEqual(card["falls"], 0, text)
        self.assertEqual(card["collisions"], 0, text)
        self.assertGreater(card["coverage"]["team"], max(card["coverage"]["by_robot"].values()), text)
        check_screenshot(self, os.path.join(rospy.get_param("~out"), "screenshots", "team.png"))


if __name__ == "__main__":
    rospy.init_node("two_robot_mission_check")
    rostest.rosrun("rugbot_scenarios", "two_robot_mission", TwoRobotMissionTest)
