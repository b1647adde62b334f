#!/usr/bin/env python3
"""The parts of a simulated SLAM log (no simulator): the route follower's commands and the
ground-truth relations written in the benchmark's format."""
import math
import os
import tempfile
import unittest

import rostest

from rugbot_mission.route import RouteFollower
from rugbot_mission.slam_relations import interpolate, keyframes, relations, relative, write_relations


def drive(follower, pose, dt=0.05, steps=4000):
    """Integrates a skid-steered robot on the follower's commands; the poses driven."""
    x, y, yaw = pose
    path = [pose]
    for _ in range(steps):
        left, right = follower.command(x, y, yaw)
        if follower.done():
            break
        v, w = (left + right) / 2, (right - left) / follower.track_width
        x, y, yaw = x + v * math.cos(yaw) * dt, y + v * math.sin(yaw) * dt, yaw + w * dt
        path.append((x, y, yaw))
    return path


class Route(unittest.TestCase):
    def test_it_turns_on_the_spot_then_drives_to_each_waypoint_in_turn(self):
        f = RouteFollower([(2.0, 0.0), (2.0, 2.0)], track_width=0.42)
        left, right = f.command(0.0, 0.0, math.pi / 2)  # facing away by 90 deg: turn only
        self.assertAlmostEqual(left + right, 0.0)
        self.assertGreater(left, 0.0)  # clockwise, the short way round
        path = drive(f, (0.0, 0.0, 0.0))
        self.assertTrue(f.done(), "the route was not driven")
        self.assertLess(math.hypot(path[-1][0] - 2.0, path[-1][1] - 2.0), f.reach)
        # On the first leg the robot keeps to the line y = 0 (it turned before driving).
        self.assertLess(max(abs(p[1]) for p in path if p[0] < 1.8), 0.01)
        self.assertEqual(f.command(*path[-1]), (0.0, 0.0))

    def test_a_waypoint_already_reached_is_passed_at_once(self):
        f = RouteFollower([(0.05, 0.0), (1.0, 0.0)], track_width=0.42)
        left, right = f.command(0.0, 0.0, 0.0)
        self.assertEqual(f.index, 1)
        self.assertGreater(left + right, 0.0)

    def test_bad_settings_are_refused(self):
        with self.assertRaises(ValueError):
            RouteFollower([(1, 0)], track_width=0.0)
        with self.assertRaises(ValueError):
            RouteFollower([(1, 0)], track_width=0.42, speed=-1.0)


class Relations(unittest.TestCase):
    def test_relative_is_the_pose_in_the_first_ones_frame(self):
        d = relative((1.0, 1.0, math.pi / 2), (1.0, 3.0, math.pi))
        for got, want in zip(d, (2.0, 0.0, math.pi / 2)):
            self.assertAlmostEqual(got, want)

    def test_interpolation_is_linear_and_wraps_the_heading(self):
        p = interpolate([0.0, 1.0], [(0.0, 0.0, 3.1), (1.0, 2.0, -3.1)], 0.5)
        self.assertAlmostEqual(p[0], 0.5)
        self.assertAlmostEqual(p[1], 1.0)
        self.assertAlmostEqual(math.remainder(p[2] - math.pi, 2 * math.pi), 0.0, places=6)
        self.assertIsNone(interpolate([0.0, 1.0], [(0, 0, 0), (1, 0, 0)], 1.5))

    def test_a_lap_driven_twice_gives_local_relations_and_revisits(self):
        # A 20 m square at 0.2 m/s, 10 scans a second, twice round: 100 s a lap.
        stamps, poses = [], []
        for k in range(2000):
            t, s = 0.1 * k, (0.02 * k) % 20.0
            side, u = int(s // 5.0), s % 5.0
            x, y = [(u, 0.0), (5.0, u), (5.0 - u, 5.0), (0.0, 5.0 - u)][side]
            stamps.append(1000.0 + t)
            poses.append((x, y, side * math.pi / 2))
        keys = keyframes(stamps, poses)
        self.assertGreater(len(keys), 70)  # 40 m in 0.5 m steps
        rels = relations(stamps, poses)
        local = [r for r in rels if r[1] - r[0] < 30.0]
        revisits = [r for r in rels if r[1] - r[0] >= 30.0]
        self.assertGreater(len(local), 140)  # two a keyframe
        # The second lap passes the first lap's places 100 s later: one relation each 2 m or so.
        self.assertTrue(8 <= len(revisits) <= 12, len(revisits))
        for t1, t2, d in revisits:
            self.assertGreater(t2 - t1, 60.0)
            self.assertLessEqual(math.hypot(d[0], d[1]), 1.0)
        # Each relation is the true relative pose.
        by_time = dict(zip(stamps, poses))
        for t1, t2, d in rels[::10]:
            for got, want in zip(d, relative(by_time[t1], by_time[t2])):
                self.assertAlmostEqual(got, want)
        path = os.path.join(tempfile.mkdtemp(), "lap.relations")
        write_relations(path, rels)
        with open(path) as f:
            first = f.readline().split()
        self.assertEqual(len(first), 8)
        self.assertEqual(float(first[0]), rels[0][0])


class SimLogParts(Route, Relations):
    """Both, as one rostest result."""


if __name__ == "__main__":
    rostest.rosrun("rugbot_mission", "sim_log_parts", SimLogParts)
