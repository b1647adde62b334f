#!/usr/bin/env python3
"""worlds/random_arena.py on ten tuning seeds (0-9): each arena is the same file from the same
seed, loads in the simulator (libsdformat and Bullet, through rugbot_driver's world_check) with
the robot standing at its start, holds the victims the generator says, every one of them
reachable by the scorecard's rasterisation, and its heaters are decoys; over the ten, every
feature and victim shape the generator has occurs."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "worlds"))

import random_arena  # noqa: E402
from rugbot_mission import world_geometry  # noqa: E402
from rugbot_mission.coverage import ReachableArea  # noqa: E402

SEEDS = range(10)


class RandomArena(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="rugbot_arenas_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def write(self, seed, name):
        path = os.path.join(self.dir, name)
        subprocess.run([sys.executable, os.path.join(ROOT, "worlds", "random_arena.py"), str(seed), "--out", path],
                       check=True, stdout=subprocess.PIPE)
        return path

    def test_a_seed_gives_the_same_arena_and_two_seeds_two(self):
        a, b, c = self.write(3, "a.world"), self.write(3, "b.world"), self.write(4, "c.world")
        with open(a) as fa, open(b) as fb, open(c) as fc:
            text_a, text_b, text_c = fa.read(), fb.read(), fc.read()
        self.assertEqual(text_a, text_b)
        self.assertNotEqual(text_a, text_c)

    def test_every_arena_loads_with_its_victims_reachable_and_its_heaters_decoys(self):
        shapes, features = set(), set()
        for seed in SEEDS:
            path = self.write(seed, "arena_%d.world" % seed)
            r = subprocess.run(["rosrun", "rugbot_driver", "world_check", path], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, "seed %d: %s" % (seed, r.stdout[-2000:]))
            self.assertNotIn("skipped", r.stdout, "seed %d: the simulator skipped part of the arena" % seed)
            _, arena, names = random_arena.generate(seed)
            loaded = re.findall(r"^victim \d+ (\S+) at \(([-\d.]+), ([-\d.]+)", r.stdout, re.M)
            self.assertEqual([n for n, _, _ in loaded], names, "seed %d" % seed)
            self.assertGreaterEqual(len(names), 3, "seed %d" % seed)
            start = re.search(r"robot after 2 s at \(([-\d.]+), ([-\d.]+)", r.stdout)
            reach = ReachableArea(path, (float(start.group(1)), float(start.group(2))), radius=random_arena.ROBOT_RADIUS)
            for name, x, y in loaded:
                self.assertTrue(reach.reaches(float(x), float(y)), "seed %d: %s is out of reach" % (seed, name))
                shapes.add(name.split("_", 2)[2])
            decoys = world_geometry.heat_sources(path)
            self.assertGreaterEqual(len(decoys), 1, "seed %d" % seed)
            self.assertTrue(all(d[0].startswith("heater_decoy") for d in decoys), decoys)
            with open(path) as f:
                head = f.read().split("-->")[0]
            features |= {k for k in ("ramp passage", "step field", "10 cm deck", "ditch", "(a void)") if k in head}
            for x0, y0, x1, y1 in arena.ditches:  # a pit is no floor to reach
                self.assertFalse(reach.reaches((x0 + x1) / 2, (y0 + y1) / 2, within=0.05), "seed %d: a ditch is reachable" % seed)
        self.assertEqual(shapes, set(random_arena.SHAPES))
        self.assertEqual(features, {"ramp passage", "step field", "10 cm deck", "ditch", "(a void)"})

    def test_a_negative_seed_is_refused(self):
        r = subprocess.run([sys.executable, os.path.join(ROOT, "worlds", "random_arena.py"), "-1"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("seed must be >= 0", r.stdout)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("rugbot_scenarios", "random_arena", RandomArena, sys.argv)
