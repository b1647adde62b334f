#!/usr/bin/env python3
"""The scorecard's parts: the reachable area of a world, coverage of a map, victim matching and
the scorecard of a hand-made mission log (its YAML and pictures)."""
import math
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np
import yaml

from rugbot_mission import scorecard, world_geometry
from rugbot_mission.coverage import MapGrid, ReachableArea
from rugbot_mission.scorecard import MissionLog, Pose2D
from rugbot_mission.victim_matching import match

WALL = ('<model name="{n}"><static>true</static><pose>{x} {y} 0.5 0 0 {yaw}</pose><link name="link">'
        '<collision name="c"><geometry><box><size>{l} 0.1 1</size></box></geometry></collision></link></model>')


def world(path, walls):
    """An SDF world of 1 m high walls [(x, y, yaw, length)]."""
    models = "\n".join(WALL.format(n="w%d" % i, x=x, y=y, yaw=yaw, l=l) for i, (x, y, yaw, l) in enumerate(walls))
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?><sdf version="1.7"><world name="t">%s</world></sdf>' % models)
    return path


class Scorecard(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="rugbot_scorecard_")
        # A 4 x 2 m box room split by a wall with a 1 m door (x = 0, y from -1 to 0), and a
        # 0.4 m wide pocket the body cannot enter (x from 2 to 3, behind a wall at y = 0.6).
        half_pi = math.pi / 2
        self.room = world(os.path.join(self.dir, "room.world"), [
            (0, -1, 0, 4.1), (0, 1, 0, 4.1), (-2, 0, half_pi, 2.1), (2, 0, half_pi, 2.1),
            (0, -0.5, half_pi, 1.0), (1.5, 0.6, 0, 1.0)])

    def tearDown(self):
        shutil.rmtree(self.dir)

    def test_reachable_area_is_the_floor_the_body_sweeps(self):
        r = ReachableArea(self.room, (-1.0, 0.0), radius=0.3)
        inner = 3.9 * 1.9  # the floor inside the walls' faces
        self.assertLess(r.area(), inner)
        self.assertGreater(r.area(), 0.7 * inner)
        # Through the door into the right half; but not behind the pocket's wall (0.35 m gap).
        self.assertTrue(r.mask[r.cell(1.0, -0.5)[1], r.cell(1.0, -0.5)[0]])
        self.assertFalse(r.mask[r.cell(1.5, 0.8)[1], r.cell(1.5, 0.8)[0]])
        self.assertFalse(r.mask[r.cell(0.0, -0.5)[1], r.cell(0.0, -0.5)[0]], "inside the wall")

    def test_a_point_is_reached_when_the_body_comes_within_reach_of_it(self):
        r = ReachableArea(self.room, (-1.0, 0.0), radius=0.3)
        self.assertTrue(r.reaches(1.0, -0.5, within=0.1))
        # In the pocket: 0.4 m behind its wall's face, farther than 0.2 from any reachable cell.
        self.assertFalse(r.reaches(1.5, 0.8, within=0.2))
        self.assertTrue(r.reaches(1.5, 0.8, within=0.9))
        self.assertFalse(r.reaches(10.0, 10.0), "outside the raster")

    def test_a_ditch_in_a_floor_of_slabs_is_no_floor_to_reach(self):
        # The room's ground plane 0.3 m down, its floor two slabs with a 0.6 m ditch between
        # them across the left half (x from -1.3 to -0.7, y from -1 to 0.2): the body keeps off
        # it and passes it at its open end (0.8 m clear to the wall at y = 1).
        half_pi = math.pi / 2
        path = world(os.path.join(self.dir, "ditch.world"), [
            (0, -1, 0, 4.1), (0, 1, 0, 4.1), (-2, 0, half_pi, 2.1), (2, 0, half_pi, 2.1)])
        slab = ('<model name="{n}"><static>true</static><pose>{x} {y} -0.15 0 0 0</pose><link name="link">'
                '<collision name="c"><geometry><box><size>{sx} {sy} 0.3</size></box></geometry></collision></link></model>')
        floor = "".join(slab.format(n="f%d" % i, x=x, y=y, sx=sx, sy=sy) for i, (x, y, sx, sy) in enumerate(
            [(-1.65, 0, 0.7, 2.0), (0.65, 0, 2.7, 2.0), (-1.0, 0.6, 0.6, 0.8)]))
        ground = ('<model name="ground"><static>true</static><pose>0 0 -0.3 0 0 0</pose><link name="link">'
                  '<collision name="c"><geometry><plane><normal>0 0 1</normal></plane></geometry></collision></link></model>')
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace("</world>", ground + floor + "</world>"))
        r = ReachableArea(path, (-1.65, -0.5), radius=0.3)
        self.assertFalse(r.reaches(-1.0, -0.5, within=0.05), "in the ditch")
        self.assertTrue(r.reaches(1.0, -0.5, within=0.05), "past it, round its open end")
        self.assertTrue(r.mask[r.cell(-1.0, 0.6)[1], r.cell(-1.0, 0.6)[0]], "on the slab beyond its end")
        level = ReachableArea(self.room, (-1.0, 0.0), radius=0.3)
        self.assertTrue(level.reaches(-1.0, -0.5, within=0.05), "a ground plane at the floor is floor everywhere")

    def test_heat_sources_and_what_the_robot_drives_onto_are_read_from_the_world(self):
        path = os.path.join(self.dir, "things.world")
        with open(path, "w") as f:
            f.write('<?xml version="1.0"?><sdf version="1.7"><world name="t">'
                    '<model name="heater"><pose>1 2 0 0 0 0</pose><plugin name="thermal" filename="rugbot_thermal"/></model>'
                    '<model name="victim"><pose>3 2 0 0 0 0</pose><plugin name="t" filename="rugbot_thermal"/>'
                    '<plugin name="v" filename="rugbot_victim"/></model>'
                    '<model name="deck"><pose>0 0 0.05 0 0 0</pose><link name="l"><collision name="c"><geometry>'
                    '<box><size>1 1 0.1</size></box></geometry></collision></link></model>'
                    '<model name="ramp"><pose>0 0 0.1 0 -0.26 0</pose><link name="l"><collision name="c"><geometry>'
                    '<box><size>1 1 0.05</size></box></geometry></collision></link></model>'
                    '<model name="crate"><pose>0 0 0.15 0 0 0</pose><link name="l"><collision name="c"><geometry>'
                    '<box><size>1 1 0.3</size></box></geometry></collision></link></model>'
                    '</world></sdf>')
        self.assertEqual(world_geometry.heat_sources(path), [("heater", 1.0, 2.0)])
        self.assertEqual(world_geometry.driven_on(path), {"deck", "ramp"})

    def test_a_start_in_a_wall_or_a_world_without_walls_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "not on free floor"):
            ReachableArea(self.room, (0.0, -0.5))
        empty = world(os.path.join(self.dir, "empty.world"), [])
        with self.assertRaisesRegex(ValueError, "no walls"):
            ReachableArea(empty, (0.0, 0.0))

    def test_coverage_counts_reachable_cells_a_map_has_seen_free(self):
        r = ReachableArea(self.room, (-1.0, 0.0), radius=0.3)
        # A map of the left half free, in a map frame whose origin is the world's (-1, 0) turned
        # by 90 degrees (the robot started there facing +y), placed by world_from_map.
        res = 0.05
        w, h = 160, 160  # 8 x 8 m, origin (-4, -4) in the map frame
        to_world = Pose2D(-1.0, 0.0, math.pi / 2)
        data = np.full((h, w), -1, dtype=np.int16)
        jj, ii = np.meshgrid(np.arange(w), np.arange(h))
        wx, wy = to_world.apply(-4.0 + (jj + 0.5) * res, -4.0 + (ii + 0.5) * res)
        data[wx < 0.0] = 0
        grid = MapGrid(data.ravel().tolist(), w, h, res, (-4.0, -4.0))
        left = r.covered(grid, to_world.apply)
        self.assertGreater(left, 0.35)
        self.assertLess(left, 0.65)
        data[:] = 0
        full = MapGrid(data.ravel().tolist(), w, h, res, (-4.0, -4.0))
        self.assertAlmostEqual(r.covered(full, to_world.apply), 1.0, places=6)
        data[:] = 100
        self.assertEqual(r.covered(MapGrid(data.ravel().tolist(), w, h, res, (-4.0, -4.0)), to_world.apply), 0.0)

    def test_each_true_victim_matches_at_most_one_report_nearest_first(self):
        truth = [(1, "a", 0.0, 0.0), (2, "b", 3.0, 0.0)]
        m = match([(10, 0.3, 0.0), (11, 0.1, 0.0), (12, 3.6, 0.0), (13, 2.8, 0.1)], truth, 0.5)
        self.assertEqual(sorted(m), [11, 13])
        self.assertEqual(m[11][1], "a")
        self.assertAlmostEqual(m[13][2], math.hypot(0.2, 0.1))
        self.assertEqual(match([(1, 5.0, 5.0)], truth), {})

    def test_a_fall_is_a_tip_over_or_a_landing_from_beyond_what_the_robot_takes(self):
        log = MissionLog("room.world", Pose2D(), 60.0)
        log.events = [(1.0, "fall", "landed", 0.0, 0.0, 0.18), (2.0, "fall", "landed", 0.0, 0.0, 0.25),
                      (3.0, "tip-over", "tilted", 0.0, 0.0, 0.0), (4.0, "fall", "landed", 0.0, 0.0, 0.03)]
        card = scorecard.compute(log)
        self.assertEqual((card["falls"], card["harmless_drops"]), (2, 2))
        self.assertEqual(scorecard.compute(log, harmless_fall=0.02)["falls"], 4)
        self.assertIn("0.250 m", card["events"][1])
        self.assertIn("falls 2 (and 2 harmless drops of 18 cm or less)", scorecard.summary(card))

    def test_the_scorecard_of_a_mission_log(self):
        log = MissionLog("room.world", Pose2D(-1.0, 0.0, 0.0), 60.0)
        log.t_start, log.t_end = 10.0, 70.0
        log.path = [(10.0 + k, -1.0 + 0.1 * k, 0.0) for k in range(21)]  # 2 m
        log.events = [(40.0, "collision", "w1::link::c", 0.5, 0.0, 0.0), (45.0, "collision", "step::link::c", 0.6, 0.0, 0.0),
                      (50.0, "fall", "landed", 0.8, 0.0, 0.084)]  # off a 10 cm deck: harmless by Remark 3.2
        log.driven_on = {"step"}
        log.behaviour_time = {"motion_planner": 45.0, "obstacle_avoidance": 15.0}
        log.stuck_time = 3.0
        log.coverage = [(10.0, 0.1), (70.0, 0.6)]
        log.interventions = [(50.0, "restarted the autonomy: back_off: needs the operator")]
        log.answers = [(30.0, 1, True)]
        log.world_from_map = Pose2D(-1.0, 0.0, math.pi / 2)  # map (x, y) -> world (-1 - y, x)
        log.truth_victims = [(1, "victim_1", 1.5, -0.5), (2, "victim_2", -1.5, 0.5)]
        log.reports = [(1, "confirmed", -0.4, -2.3), (2, "pending", 0.0, 1.0)]  # world (1.3, -0.4), (-2, 0)
        log.reachable_area = 5.2
        log.ended_because = "test"
        log.decoys = [("heater", -2.2, 0.1), ("far_heater", 1.0, 0.9)]
        log.unreachable = {"victim_2"}
        card = scorecard.compute(log)
        v = card["victims"]
        self.assertEqual((v["true"], v["found"], v["false_reports"]), (2, 1, 1))
        self.assertEqual((v["reachable"], v["found_reachable"], v["unreachable"]), (1, 1, ["victim_2"]))
        # The false report at (-2, 0) is 0.22 m from the heater: the decoy was reported.
        self.assertEqual(v["decoys_reported"], ["heater"])
        self.assertEqual(v["missed"], ["victim_2"])
        self.assertEqual(v["reports"][0]["matched"], "victim_1")
        self.assertEqual(v["reports"][0]["world"], [1.3, -0.4])
        self.assertAlmostEqual(v["reports"][0]["error_m"], math.hypot(0.2, 0.1), places=3)
        self.assertIsNone(v["reports"][1]["matched"])
        self.assertEqual(card["coverage"]["final"], 0.6)
        self.assertEqual(card["coverage"]["over_time"], [[0.0, 0.1], [60.0, 0.6]])
        self.assertAlmostEqual(card["path_length_m"], 2.0)
        self.assertEqual((card["collisions"], card["falls"], card["operator_interventions"]), (1, 0, 1))
        self.assertEqual(card["step_contacts"], 1, "a step the robot climbs is touched, not collided with")
        self.assertEqual(card["harmless_drops"], 1)
        self.assertEqual(card["behaviour_share"], {"motion_planner": 0.75, "obstacle_avoidance": 0.25})
        text = scorecard.summary(card)
        self.assertIn("victims found 1 of 2", text)
        self.assertIn("missed victim_2", text)
        self.assertIn("decoys reported heater", text)
        # Written and read back; the pictures are PNGs with more than one colour.
        path = os.path.join(self.dir, "scorecard.yaml")
        scorecard.write_yaml(card, path)
        with open(path) as f:
            self.assertEqual(yaml.safe_load(f), card)
        grid = MapGrid([0] * 400, 20, 20, 0.1, (-1.0, -1.0))
        for draw, name in ((lambda p: scorecard.plot(card, p), "card.png"),
                           (lambda p: scorecard.plot_map(grid, log, card, p), "map.png")):
            p = os.path.join(self.dir, name)
            draw(p)
            from PIL import Image
            img = np.asarray(Image.open(p).convert("RGB"))
            self.assertGreater(len(np.unique(img.reshape(-1, 3), axis=0)), 10, name)
        # A long site is drawn as a long picture, not as a strip across a square one.
        long_grid = MapGrid([0] * 4000, 10, 400, 0.1, (-0.5, -20.0))  # along the world x axis
        p = os.path.join(self.dir, "long_map.png")
        scorecard.plot_map(long_grid, log, card, p)
        from PIL import Image
        w, h = Image.open(p).size
        self.assertGreater(w / h, 2.0, (w, h))
        self.assertLess(w / h, 1.5 * 400 / 10, (w, h))
        # A team's missions draw at the same moment from their own threads: every picture is made.
        import threading
        errors = []

        def both(k):
            try:
                scorecard.plot(card, os.path.join(self.dir, "card%d.png" % k))
                scorecard.plot_map(grid, log, card, os.path.join(self.dir, "map%d.png" % k))
            except Exception as e:  # reported below
                errors.append(e)
        threads = [threading.Thread(target=both, args=(k,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        for k in range(4):
            self.assertTrue(os.path.exists(os.path.join(self.dir, "map%d.png" % k)))

    def test_the_team_scorecard_counts_a_victim_two_robots_saw_once(self):
        def card(found, collisions=0):
            return {"sim_time_s": 240.0, "victims": {"found": found}, "falls": 0, "collisions": collisions,
                    "operator_interventions": 1}
        truth = [(1, "victim_1", 1.5, -0.5), (2, "victim_2", -1.5, 0.5), (3, "victim_3", 0.0, 3.0)]
        # Victim 1 seen by both and merged; victim 2 by robot 2 alone, and left twice by the merging.
        merged = [(1, "confirmed", 1.4, -0.4), (2, "confirmed", -1.4, 0.5), (3, "pending", -1.7, 0.6), (4, "pending", 5.0, 5.0)]
        team = scorecard.team_compute({"robot1": card(1), "robot2": card(2, collisions=1)}, merged, truth, 0.9,
                                      {"robot1": 0.5, "robot2": 0.6})
        v = team["victims"]
        self.assertEqual((v["found"], v["duplicates"], v["false_reports"]), (2, 1, 2))
        self.assertEqual(v["found_by_robot"], {"robot1": 1, "robot2": 2})
        self.assertEqual(v["missed"], ["victim_3"])
        self.assertEqual([r["matched"] for r in v["reports"]], ["victim_1", "victim_2", None, None])
        self.assertEqual(team["coverage"], {"team": 0.9, "by_robot": {"robot1": 0.5, "robot2": 0.6}})
        self.assertEqual((team["collisions"], team["operator_interventions"]), (1, 2))
        text = scorecard.team_summary(team)
        self.assertIn("victims found 2 of 3", text)
        self.assertIn("alone: robot1 1, robot2 2", text)
        self.assertIn("duplicates 1", text)

    def test_a_teams_coverage_is_the_union_of_what_its_maps_saw(self):
        r = ReachableArea(self.room, (-1.0, 0.0), radius=0.3)
        res, w, h = 0.05, 160, 160
        jj, ii = np.meshgrid(np.arange(w), np.arange(h))
        x = -4.0 + (jj + 0.5) * res
        left, right = np.full((h, w), -1, dtype=np.int16), np.full((h, w), -1, dtype=np.int16)
        left[x < 0.0], right[x >= 0.0] = 0, 0
        ident = Pose2D().apply
        a = r.seen(MapGrid(left.ravel().tolist(), w, h, res, (-4.0, -4.0)), ident)
        b = r.seen(MapGrid(right.ravel().tolist(), w, h, res, (-4.0, -4.0)), ident)
        self.assertLess(r.share(a), 0.7)
        self.assertLess(r.share(b), 0.7)
        self.assertAlmostEqual(r.share(a | b), 1.0, places=6)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("rugbot_mission", "scorecard", Scorecard, sys.argv)
