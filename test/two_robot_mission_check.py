#!/usr/bin/env python3
"""rostest: whether two robots under one operator find more than either robot alone. It runs
scripts/team-vs-alone (three missions of the run command, each on its own ROS master: robot1
alone, robot2 alone, the team, the same world, starts and sim time) and checks the team's goals:
more victims found together than by either alone, none counted twice, no fall, no collision,
more of the site mapped, and the team's picture shows the maps and a numbered victim."""
import math
import os
import subprocess
import unittest

import rospy
import rostest
import yaml
from screenshot_check import check_screenshot

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))


def merged_twice(cards, robots=("robot1", "robot2"), radius=1.0):
    """The victims both robots found that the merged list (the team's scorecard) holds more than
    once: another merged report within `radius` of the one matched to it. A robot's own tracker
    may report one victim twice (a first detection placed 0.6 m off); only what both saw tests
    the merging."""
    found = [{r["matched"] for r in cards[k]["victims"]["reports"] if r["matched"]} for k in robots]
    reports = cards["team"]["victims"]["reports"]
    twice = []
    for name in sorted(set.intersection(*found)):
        p = next((r["world"] for r in reports if r["matched"] == name), None)
        if p is not None and any(r["matched"] != name and math.hypot(r["world"][0] - p[0], r["world"][1] - p[1]) < radius
                                 for r in reports):
            twice.append(name)
    return twice


def mapped_share(picture, coverage, reachable_m2, rviz=os.path.join(ROOT, "rviz", "two_robots.rviz")):
    """The share of the team's picture that `coverage` of `reachable_m2` fills, drawn at the rviz
    config's top-down Scale [px a metre]."""
    from PIL import Image
    with open(rviz) as f:
        scale = yaml.safe_load(f)["Visualization Manager"]["Views"]["Current"]["Scale"]
    width, height = Image.open(picture).size
    return coverage * reachable_m2 * scale ** 2 / float(width * height)


class TwoRobotMissionTest(unittest.TestCase):
    def test_team_finds_more_than_either_robot_alone(self):
        out = rospy.get_param("~out")
        env = dict(os.environ, OUT=out, MINUTES=str(rospy.get_param("~minutes", 5)))
        rc = subprocess.call([os.path.join(ROOT, "scripts", "team-vs-alone")], env=env)
        self.check(out, rc)

    def check(self, out, rc):
        cards = {}
        for name in ("robot1_alone", "robot2_alone", "team"):
            path = os.path.join(out, name, "scorecard.yaml")
            self.assertTrue(os.path.exists(path), "no scorecard of the %s mission (see %s.log)" % (name, os.path.join(out, name)))
            with open(path) as f:
                cards[name] = yaml.safe_load(f)
        for robot in ("robot1", "robot2"):
            with open(os.path.join(out, "team", robot, "scorecard.yaml")) as f:
                cards[robot] = yaml.safe_load(f)
        team = cards["team"]
        found = {k: cards[k]["victims"]["found"] for k in ("robot1_alone", "robot2_alone", "team")}
        text = ", ".join("%s %d" % kv for kv in sorted(found.items()))
        self.assertGreater(found["team"], max(found["robot1_alone"], found["robot2_alone"]),
                           "the team found no more than one robot alone: " + text)
        self.assertEqual(rc, 0, "team-vs-alone's verdict disagrees: " + text)
        self.assertEqual(merged_twice(cards), [], "victims both robots saw are in the merged list twice")
        for k, c in cards.items():
            self.assertEqual(c["falls"], 0, k)
            self.assertEqual(c["collisions"], 0, k)
        self.assertGreater(team["coverage"]["team"], max(cards["robot1_alone"]["coverage"]["final"],
                                                         cards["robot2_alone"]["coverage"]["final"]))
        # The picture shows what the team mapped. rviz/two_robots.rviz draws the 48 m site top-down
        # at its Scale (30 px a metre) in a wide picture (1520 x 643), so the maps' free floor
        # covers about the team's coverage of the reachable area: a team that covered 40 % drew
        # 0.096 of the picture, 1.04 times that. A fixed 0.10 had failed that run, its maps
        # plainly drawn. Three quarters of it must show: a robot's map left out fails.
        picture = os.path.join(out, "team", "screenshots", "team.png")
        self.assertTrue(os.path.exists(picture), "no team picture at " + picture)
        check_screenshot(self, picture, min_free=0.75 * mapped_share(picture, team["coverage"]["team"],
                                                                     cards["robot1"]["coverage"]["reachable_area_m2"]))


if __name__ == "__main__":
    rospy.init_node("two_robot_mission_check")
    rostest.rosrun("rugbot_scenarios", "two_robot_mission", TwoRobotMissionTest)
