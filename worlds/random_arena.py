#!/usr/bin/env python3
"""Writes a random but valid rescue arena from a seed, in the NIST / RoboCup Rescue style, for
missions on material no one tuned the stack on (scripts/mission-suite runs many of them).

The arena is a maze on a grid of 2 m cells (a random spanning tree, so it has dead ends and
voids, with some walls removed again so that it also has loops), its openings full, 1.2 m doors
or narrow 0.8 m doors just wider than the 0.64 m robot. Some openings are ramp passages: a 15 deg
ramp up, a plateau and a ramp down between side walls. Cells may hold a 10 cm deck (a step up
and down), a step field of 5-15 cm blocks, a ditch (a 0.3 m deep pit against a wall, to be seen
and kept off), loose debris, heater decoys and victims of several
shapes: the torso-and-head model, a lying body, a sitting body against a wall, a cylinder, a
head alone in a hole, a victim behind debris. Each victim's temperature, motion and CO2 are
drawn from ranges. Every victim is reachable: the generator checks it with the scorecard's own
rasterisation of the reachable area (rugbot_mission.coverage.ReachableArea.reaches) and draws
again where one is not.

    worlds/random_arena.py SEED [--out FILE]     # default: out/arenas/arena_SEED.world
    worlds/random_arena.py SEED --describe        # what the seed gives, without writing
    worlds/random_arena.py SEED --png arena.png   # and a picture of it from above

The same seed gives the same file. Seeds tuned on and seeds reported on are kept apart: see
scripts/mission-suite.
"""
import argparse
import math
import os
import random
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "src", "rugbot_mission", "src"))

from generate_arenas import World, WALL_T  # noqa: E402  (the hand-made arenas' writer)

CELL = 2.0           # [m] the maze's grid
DOOR = 1.2           # [m] clear, as NIST's grid
NARROW = 0.8         # [m] clear: the robot is 0.64 m wide
RAMP_DEG = 15.0
RAMP_WIDTH = 1.2     # [m] clear between the passage's side walls
PLATEAU = 0.6        # [m] long
DITCH_DEPTH = 0.3    # [m] deeper than the 18 cm the Rugbot drops unharmed (Remark 3.2's h_u^f)
DITCH_SIZE = (0.6, 1.2)  # [m] into the cell from its wall, and along the wall: 1.3 m clear beside it
ROBOT_RADIUS = 0.33  # [m] what the mission's scorecard uses
SIZES = [(8, 6), (10, 6), (10, 8), (12, 8)]
SHAPES = ["torso", "lying", "sitting", "cylinder", "head", "debris"]
GREY = (0.55, 0.52, 0.48)
SKIN = (0.86, 0.64, 0.50)
WALL_RGB = [(0.85, 0.75, 0.20), (0.95, 0.50, 0.10), (0.80, 0.15, 0.12), (0.70, 0.70, 0.72)]


class ArenaWorld(World):
    """The hand-made arenas' writer, remembering its boxes and victims for the arena's picture."""

    def __init__(self, *args):
        super().__init__(*args)
        self.boxes = []    # (name, centre, size, yaw)
        self.marks = []    # (kind, name, x, y)

    def box(self, name, centre, size, rgb=None, rpy=(0, 0, 0), temperature=None):
        super().box(name, centre, size, rgb, rpy, temperature)
        self.boxes.append((name, centre, size, rpy[2]))

    def slab(self, name, x0, y0, x1, y1, depth):
        """A floor slab from (x0, y0) to (x1, y1), its top at the floor: not drawn (the floor)."""
        super().box(name, ((x0 + x1) / 2, (y0 + y1) / 2, -depth / 2), (x1 - x0, y1 - y0, depth), GREY)


def draw(w, arena, path):
    """A top view of the arena: walls black, floor features shaded by height, victims green,
    heaters red, the start blue."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon
    fig, ax = plt.subplots(figsize=(1.0 + arena.width * 0.8, 1.0 + arena.height * 0.8))
    for name, (cx, cy, cz), (sx, sy, sz), yaw in sorted(w.boxes, key=lambda b: b[1][2] + b[2][2] / 2):
        c, s = math.cos(yaw), math.sin(yaw)
        corners = [(cx + c * u - s * v, cy + s * u + c * v) for u, v in
                   ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]
        top = cz + sz / 2
        colour = "black" if top >= 0.9 else plt.cm.copper(min(top / 0.4, 1.0))
        ax.add_patch(Polygon(corners, closed=True, color=colour, lw=0))
    for x0, y0, x1, y1 in arena.ditches:
        ax.add_patch(Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], closed=True, facecolor="tab:blue", alpha=0.5,
                             hatch="xx", lw=0))
    for kind, name, x, y in w.marks:
        ax.plot(x, y, "o" if kind == "victim" else "s", color="tab:green" if kind == "victim" else "tab:red", ms=9)
        ax.annotate(name.replace("victim_", "").replace("heater_decoy_", "heater "), (x, y), xytext=(5, 5),
                    textcoords="offset points", fontsize=7)
    sx, sy, yaw = w.start[0], w.start[1], w.start[5]
    ax.arrow(sx, sy, 0.4 * math.cos(yaw), 0.4 * math.sin(yaw), color="tab:blue", width=0.05)
    ax.set_xlim(arena.x0 - 0.2, -arena.x0 + 0.2)
    ax.set_ylim(arena.y0 - 0.2, -arena.y0 + 0.2)
    ax.set_aspect("equal")
    ax.set_title("arena seed %d: %g x %g m (walls black; ramps, decks, steps by height; ditches blue)" % (arena.seed, arena.width, arena.height), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


class Arena:
    """The maze's cells and edges, then what the cells hold."""

    def __init__(self, seed):
        self.seed = seed
        self.rng = random.Random(seed)
        self.width, self.height = self.rng.choice(SIZES)
        self.nx, self.ny = int(self.width / CELL), int(self.height / CELL)
        self.x0, self.y0 = -self.width / 2.0, -self.height / 2.0
        # Edge (a, b) between neighbouring cells a < b: "wall", "open", "door", "narrow", "ramp".
        self.edges = {}
        self.cell_use = {}   # cell -> what occupies its floor ("start", "deck", "steps", "ramp", "ditch")
        self.ditches = []    # (x0, y0, x1, y1) of each pit in the floor
        self.features = []   # one line each, for --describe and the world's comment

    def centre(self, c):
        return self.x0 + (c[0] + 0.5) * CELL, self.y0 + (c[1] + 0.5) * CELL

    def neighbours(self, c):
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (c[0] + dx, c[1] + dy)
            if 0 <= n[0] < self.nx and 0 <= n[1] < self.ny:
                yield n

    @staticmethod
    def edge(a, b):
        return (a, b) if a < b else (b, a)

    def build_maze(self):
        cells = [(i, j) for i in range(self.nx) for j in range(self.ny)]
        for a in cells:
            for b in self.neighbours(a):
                self.edges[self.edge(a, b)] = "wall"
        # A random depth-first spanning tree: every cell reachable, with dead ends.
        seen, stack = {(0, 0)}, [(0, 0)]
        while stack:
            c = stack[-1]
            options = [n for n in self.neighbours(c) if n not in seen]
            if not options:
                stack.pop()
                continue
            n = self.rng.choice(options)
            self.edges[self.edge(c, n)] = "tree"
            seen.add(n)
            stack.append(n)
        # Loops: a fifth of the remaining walls opened again.
        for e, kind in sorted(self.edges.items()):
            if kind == "wall" and self.rng.random() < 0.2:
                self.edges[e] = "tree"
        for e, kind in sorted(self.edges.items()):
            if kind == "tree":
                self.edges[e] = self.rng.choices(["open", "door", "narrow"], [0.45, 0.4, 0.15])[0]

    def place_ramps(self):
        """Ramp passages on up to two openings between cells that hold nothing else, each in a
        lane: the cells before and after it along the ramp are opened onto it, so that the robot
        can come at the ramp straight. A ramp's foot is 0.9-1.1 m from the wall of its cell: a
        robot that comes in from the side has no room to turn onto it (report seed 1000 had one
        so, the only way on, under the generator before this rule; seeds below 2000 are not
        reported on)."""
        candidates = sorted(e for e, kind in self.edges.items() if kind != "wall" and (0, 0) not in e)
        self.rng.shuffle(candidates)
        placed, wanted = 0, self.rng.choice([1, 2])
        for a, b in candidates:
            d = (b[0] - a[0], b[1] - a[1])
            before, after = (a[0] - d[0], a[1] - d[1]), (b[0] + d[0], b[1] + d[1])
            inside = all(0 <= c[0] < self.nx and 0 <= c[1] < self.ny for c in (before, after))
            if placed == wanted or not inside or any(c in self.cell_use for c in (a, b)):
                continue
            self.edges[(a, b)] = "ramp"
            for e in (self.edge(before, a), self.edge(b, after)):
                if self.edges[e] == "wall":
                    self.edges[e] = "door"
            self.cell_use[a] = self.cell_use[b] = "ramp"
            placed += 1

    def cell_neighbours_open(self):
        out = {}
        for (a, b), kind in self.edges.items():
            if kind != "wall":
                out.setdefault(a, []).append(b)
                out.setdefault(b, []).append(a)
        return out

    def closed_sides(self, c):
        """The sides (unit vectors towards them) of cell c that are walls: the maze's or the outer."""
        sides = []
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (c[0] + dx, c[1] + dy)
            inside = 0 <= n[0] < self.nx and 0 <= n[1] < self.ny
            if not inside or self.edges[self.edge(c, n)] == "wall":
                sides.append((dx, dy))
        return sides


def write_walls(arena, w):
    w.outer(arena.width / 2.0, arena.height / 2.0)
    for (a, b), kind in sorted(arena.edges.items()):
        if kind == "open":
            continue
        ax, ay = arena.centre(a)
        bx, by = arena.centre(b)
        mx, my = (ax + bx) / 2, (ay + by) / 2
        # The edge runs across the line a-b, from one grid vertex to the other.
        ux, uy = (0.0, 1.0) if a[1] == b[1] else (1.0, 0.0)
        h = CELL / 2
        if kind == "wall":
            w.wall(mx - ux * h, my - uy * h, mx + ux * h, my + uy * h)
            continue
        gap = {"door": DOOR, "narrow": NARROW, "ramp": RAMP_WIDTH + WALL_T}[kind]
        # Where along the edge the gap is: doors anywhere with 0.15 m of wall kept at each end.
        slack = h - gap / 2 - 0.15
        s = arena.rng.uniform(-slack, slack) if kind in ("door", "narrow") else 0.0
        lo, hi = s - gap / 2, s + gap / 2
        # wall() adds WALL_T / 2 at each end: the gap's edges are kept clear.
        w.wall(mx - ux * h, my - uy * h, mx + ux * (lo - WALL_T / 2), my + uy * (lo - WALL_T / 2))
        w.wall(mx + ux * (hi + WALL_T / 2), my + uy * (hi + WALL_T / 2), mx + ux * h, my + uy * h)
        if kind == "ramp":
            ramp_passage(arena, w, a, b)


def ramp_passage(arena, w, a, b):
    """A 15 deg ramp up from cell a, a plateau on the edge, a ramp down into cell b."""
    ax, ay = arena.centre(a)
    bx, by = arena.centre(b)
    rise = arena.rng.uniform(0.12, 0.20)
    n = len(arena.features) + 1
    ramp_over(w, "%d" % n, (ax + bx) / 2, (ay + by) / 2, (bx - ax) / CELL, (by - ay) / CELL, rise)
    arena.features.append("ramp passage %d: %.0f deg up %.2f m, from cell %s to %s" % (n, RAMP_DEG, rise, a, b))


def ramp_over(w, name, mx, my, dx, dy, rise):
    """A ramp passage centred at (mx, my) along the unit vector (dx, dy): 15 deg up by `rise`, a
    plateau, 15 deg down, between side walls along the plateau and the ramps' upper halves (no
    drop at the sides)."""
    yaw = math.atan2(dy, dx)
    alpha = math.radians(RAMP_DEG)
    length = rise / math.sin(alpha)
    run = length * math.cos(alpha)
    t = 0.05
    for sign, part in ((-1.0, "up"), (1.0, "down")):
        # A slab rising towards the plateau from its foot, `sign` sides of the middle.
        fx, fy = mx + sign * dx * (PLATEAU / 2 + run), my + sign * dy * (PLATEAU / 2 + run)
        along = length / 2 * math.cos(alpha) + t / 2 * math.sin(alpha)
        cz = length / 2 * math.sin(alpha) - t / 2 * math.cos(alpha)
        w.box("ramp_%s_%s" % (name, part), (fx - sign * dx * along, fy - sign * dy * along, cz), (length, RAMP_WIDTH, t), GREY,
              rpy=(0, -alpha, yaw if sign < 0 else yaw + math.pi))
    w.box("plateau_%s" % name, (mx, my, rise / 2), (PLATEAU, RAMP_WIDTH, rise), GREY, rpy=(0, 0, yaw))
    half = PLATEAU / 2 + run / 2
    off = RAMP_WIDTH / 2 + WALL_T / 2
    px, py = -dy, dx
    for side in (-1.0, 1.0):
        sx, sy = mx + side * px * off, my + side * py * off
        w.wall(sx - dx * (half - WALL_T / 2), sy - dy * (half - WALL_T / 2), sx + dx * (half - WALL_T / 2), sy + dy * (half - WALL_T / 2))


def place_floor(arena, w):
    """10 cm decks, step fields and debris in cells the ramps and the start leave free."""
    free = [c for c in sorted((i, j) for i in range(arena.nx) for j in range(arena.ny)) if c not in arena.cell_use]
    arena.rng.shuffle(free)
    for c in free[:arena.rng.choice([0, 1, 1])]:
        cx, cy = arena.centre(c)
        size = CELL - WALL_T - 0.5  # a step at each side of it, 0.25 m in from the walls
        w.box("deck_%d_%d" % c, (cx, cy, 0.05), (size, size, 0.10), GREY)
        arena.cell_use[c] = "deck"
        arena.features.append("10 cm deck in cell %s" % (c,))
    free = [c for c in free if c not in arena.cell_use]
    for c in free[:arena.rng.choice([1, 1, 2])]:
        cx, cy = arena.centre(c)
        # A 4 x 3 field of 0.3 m blocks against one side, a 0.8 m lane beside it.
        along_x = arena.rng.random() < 0.5
        side = arena.rng.choice([-1.0, 1.0])
        for i in range(4):
            for j in range(3):
                hh = arena.rng.choice([0.05, 0.10, 0.15])
                u, v = -0.45 + 0.3 * i, side * (0.9 - 0.05 - 0.15 - 0.3 * j)
                x, y = (cx + u, cy + v) if along_x else (cx + v, cy + u)
                w.box("step_field_%d_%d_%d_%d" % (c[0], c[1], i, j), (x, y, hh / 2), (0.3, 0.3, hh), GREY)
        arena.cell_use[c] = "steps"
        arena.features.append("step field in cell %s" % (c,))
    for k in range(arena.rng.randint(2, 5)):
        c = arena.rng.choice([c for c in free if c not in arena.cell_use] or free)
        cx, cy = arena.centre(c)
        sx, sy, sz = arena.rng.uniform(0.08, 0.25), arena.rng.uniform(0.08, 0.25), arena.rng.uniform(0.04, 0.12)
        w.box("debris_%d" % (k + 1), (cx + arena.rng.uniform(-0.6, 0.6), cy + arena.rng.uniform(-0.6, 0.6), sz / 2),
              (sx, sy, sz), (0.52, 0.48, 0.42), rpy=(0, 0, arena.rng.uniform(0, math.pi)))


def place_ditches(arena):
    """Up to one ditch, in a cell nothing else uses: a pit against one of the cell's walls, the
    way past it beside it. The robot must see it (the inclined laser) and keep off it."""
    free = [c for c in sorted((i, j) for i in range(arena.nx) for j in range(arena.ny)) if c not in arena.cell_use]
    arena.rng.shuffle(free)
    for c in free[:arena.rng.choice([0, 1, 1])]:
        sides = arena.closed_sides(c)
        if not sides:
            continue
        dx, dy = arena.rng.choice(sides)
        cx, cy = arena.centre(c)
        into, along = DITCH_SIZE
        # From the wall's face into the cell.
        face = CELL / 2 - WALL_T / 2
        mx, my = cx + dx * (face - into / 2), cy + dy * (face - into / 2)
        hx, hy = (into / 2, along / 2) if dx else (along / 2, into / 2)
        arena.ditches.append((mx - hx, my - hy, mx + hx, my + hy))
        arena.cell_use[c] = "ditch"
        arena.features.append("ditch %.1f x %.1f m, %.1f m deep, against the wall of cell %s" % (into, along, DITCH_DEPTH, c))


def write_floor(arena, w):
    """With a ditch, the ground plane lies DITCH_DEPTH down and the floor is a slab per cell, the
    cell of a pit (one at most: a ditch's cell is its own) in up to four slabs around it. Without
    one, the ground plane is the floor."""
    if not arena.ditches:
        return
    w.ground_z = -DITCH_DEPTH
    for i in range(arena.nx):
        for j in range(arena.ny):
            x0, y0 = arena.x0 + i * CELL, arena.y0 + j * CELL
            x1, y1 = x0 + CELL, y0 + CELL
            pit = next((d for d in arena.ditches if d[0] < x1 and d[2] > x0 and d[1] < y1 and d[3] > y0), None)
            if pit is None:
                w.slab("floor_%d_%d" % (i, j), x0, y0, x1, y1, DITCH_DEPTH)
                continue
            px0, py0, px1, py1 = max(pit[0], x0), max(pit[1], y0), min(pit[2], x1), min(pit[3], y1)
            parts = [(x0, y0, x1, py0), (x0, py1, x1, y1), (x0, py0, px0, py1), (px1, py0, x1, py1)]
            for k, (a, b, c, d) in enumerate(parts):
                if c - a > 1e-6 and d - b > 1e-6:
                    w.slab("floor_%d_%d_%d" % (i, j, k), a, b, c, d, DITCH_DEPTH)


def victim_plugin(rng):
    moving = rng.random() < 0.6
    return dict(temperature=round(rng.uniform(33.0, 38.0), 1),
                motion=round(rng.uniform(0.02, 0.08), 3) if moving else 0.0,
                period=round(rng.uniform(1.0, 2.5), 2),
                co2=round(rng.uniform(300, 1800)) if rng.random() < 0.6 else 0)


def plugin_xml(values):
    return ('\n    <plugin name="victim" filename="rugbot_victim">%s</plugin>' %
            "".join("<%s>%g</%s>" % (k, v, k) for k, v in values.items()))


def link(name, pose, geometry, rgb):
    return ('      <link name="%s">\n        <pose>%s</pose>\n'
            '        <collision name="collision"><geometry>%s</geometry></collision>\n'
            '        <visual name="visual"><geometry>%s</geometry>\n'
            "          <material><diffuse>%s 1</diffuse></material></visual>\n      </link>\n"
            % (name, " ".join("%.4g" % v for v in pose), geometry, geometry, " ".join("%.3g" % v for v in rgb)))


def box(size):
    return "<box><size>%s</size></box>" % " ".join("%.4g" % v for v in size)


def sphere(r):
    return "<sphere><radius>%.4g</radius></sphere>" % r


def cylinder(r, length):
    return "<cylinder><radius>%.4g</radius><length>%.4g</length></cylinder>" % (r, length)


def shaped_victim(w, shape, name, x, y, yaw, values):
    """A victim model of `shape` whose origin (the victim's true place) is at (x, y) on the floor,
    its front (+x) facing `yaw`. Its warm bodies are the model's links; debris is not."""
    links = []
    if shape == "torso":
        w.include("rugbot_victim", name, (x, y, 0, 0, 0, yaw), values)
        return
    if shape == "lying":  # on its back: legs, torso, head along x
        links += [link("legs", (-0.55, 0, 0.08, 0, 0, 0), box((0.75, 0.32, 0.16)), SKIN),
                  link("torso", (0.1, 0, 0.11, 0, 0, 0), box((0.55, 0.38, 0.22)), SKIN),
                  link("head", (0.5, 0, 0.1, 0, 0, 0), sphere(0.1), SKIN)]
    elif shape == "sitting":  # against the wall behind it, legs towards the room
        links += [link("torso", (-0.05, 0, 0.3, 0, 0, 0), box((0.25, 0.36, 0.45)), SKIN),
                  link("head", (-0.05, 0, 0.63, 0, 0, 0), sphere(0.1), SKIN),
                  link("legs", (0.3, 0, 0.07, 0, 0, 0), box((0.45, 0.3, 0.14)), SKIN)]
    elif shape == "cylinder":  # a body-sized cylinder lying across
        links += [link("body", (0, 0, 0.15, 1.5708, 0, 0), cylinder(0.15, 0.8), SKIN)]
    elif shape == "head":  # a head looking out of a hole in a low pile of debris
        links += [link("head", (0, 0, 0.2, 0, 0, 0), sphere(0.11), SKIN)]
    elif shape == "debris":  # a torso and head side by side (the origin between them), the torso behind a slab
        links += [link("torso", (0, -0.12, 0.12, 0, 0, 0), box((0.5, 0.3, 0.24)), SKIN),
                  link("head", (0.0, 0.16, 0.11, 0, 0, 0), sphere(0.1), SKIN)]
    text = '    <model name="%s">\n      <static>true</static>\n      <pose>%s</pose>\n%s    %s\n    </model>' % (
        name, " ".join("%.4g" % v for v in (x, y, 0, 0, 0, yaw)), "".join(links), plugin_xml(values).strip())
    w.models.append(text)
    c, s = math.cos(yaw), math.sin(yaw)
    if shape == "head":  # the hole: four cold blocks around the head, lower than it
        for k, (u, v, sx, sy) in enumerate(((0.2, 0, 0.1, 0.5), (-0.2, 0, 0.1, 0.5), (0, 0.2, 0.3, 0.1), (0, -0.2, 0.3, 0.1))):
            w.box("%s_hole_%d" % (name, k), (x + c * u - s * v, y + s * u + c * v, 0.1), (sx, sy, 0.2), (0.5, 0.47, 0.42), rpy=(0, 0, yaw))
    if shape == "debris":  # a slab in front of the torso's half, the head beside it in view
        w.box("%s_debris" % name, (x + c * 0.4 + s * 0.12, y + s * 0.4 - c * 0.12, 0.17), (0.08, 0.45, 0.34), (0.5, 0.47, 0.42), rpy=(0, 0, yaw))


def place_things(arena, w, reachable):
    """Victims and heater decoys against walls, each reachable; a void's back first."""
    count = arena.rng.randint(3, 5)
    decoys = arena.rng.randint(1, 2)
    open_cells = arena.cell_neighbours_open()
    cells = [c for c in sorted(open_cells) if arena.cell_use.get(c) in (None, "deck") and c != (0, 0)]
    voids = [c for c in cells if len(open_cells[c]) == 1]
    arena.rng.shuffle(voids)
    others = [c for c in cells if c not in voids]
    arena.rng.shuffle(others)
    order = voids + others
    used = set()
    truth = []
    for k in range(count + decoys):
        is_victim = k < count
        for c in order:
            if c in used:
                continue
            sides = arena.closed_sides(c)
            if not sides:
                continue
            dx, dy = arena.rng.choice(sides)
            shape = arena.rng.choice(SHAPES) if is_victim else "heater"
            back = {"sitting": 0.25, "heater": 0.15}.get(shape, 0.3)
            cx, cy = arena.centre(c)
            lateral = arena.rng.uniform(-0.45, 0.45)
            # Against the wall at side (dx, dy), facing into the cell; lying bodies along the wall.
            x = cx + dx * (CELL / 2 - WALL_T / 2 - back) + (-dy) * lateral
            y = cy + dy * (CELL / 2 - WALL_T / 2 - back) + dx * lateral
            face = math.atan2(-dy, -dx)
            if shape in ("lying", "cylinder"):
                face += math.pi / 2
                lateral = 0.0
                x, y = cx + dx * (CELL / 2 - WALL_T / 2 - 0.25), cy + dy * (CELL / 2 - WALL_T / 2 - 0.25)
            z = 0.10 if arena.cell_use.get(c) == "deck" else 0.0
            if z and shape != "heater":
                continue  # the deck's top: victims stay on the floor the raster knows
            if not reachable.reaches(x, y, within=0.9):
                continue
            used.add(c)
            if is_victim:
                name = "victim_%d_%s" % (k + 1, shape)
                values = victim_plugin(arena.rng)
                shaped_victim(w, shape, name, x, y, face, values)
                truth.append(name)
                w.marks.append(("victim", name, x, y))
                arena.features.append("%s in cell %s%s: %g deg C, motion %g m, CO2 %g ppm" % (
                    name, c, " (a void)" if c in voids else "", values["temperature"], values["motion"], values["co2"]))
            else:
                name = "heater_decoy_%d" % (k - count + 1)
                w.include("heater", name, (x, y, z, 0, 0, face + math.pi / 2))
                w.marks.append(("heater", name, x, y))
                arena.features.append("%s in cell %s" % (name, c))
            break
    return truth


def generate(seed):
    """The arena of `seed` as (World, Arena, victim names). Raises RuntimeError if no valid one."""
    from rugbot_mission.coverage import ReachableArea
    arena = Arena(seed)
    arena.build_maze()
    arena.cell_use[(0, 0)] = "start"
    arena.place_ramps()
    sx, sy = arena.centre((0, 0))
    # Facing an opening of the start cell.
    first = arena.cell_neighbours_open()[(0, 0)][0]
    fx, fy = arena.centre(first)
    start = (sx - 0.3, sy - 0.3, 0, 0, 0, round(math.atan2(fy - sy, fx - sx), 4))
    w = ArenaWorld("arena_%d" % seed, "", arena.rng.choice(WALL_RGB), start)
    write_walls(arena, w)
    place_floor(arena, w)
    place_ditches(arena)
    write_floor(arena, w)
    # The reachable area of the walls so far (victims and heaters are below its 0.40 m, or are
    # obstacles it then sees): written to a temporary file so the scorecard's own code reads it.
    with tempfile.NamedTemporaryFile("w", suffix=".world", dir=HERE, delete=False) as f:
        tmp = f.name
    try:
        w.write(tmp)
        reachable = ReachableArea(tmp, start[:2], radius=ROBOT_RADIUS)
    finally:
        os.unlink(tmp)
    truth = place_things(arena, w, reachable)
    if len(truth) < 3:
        raise RuntimeError("seed %d: only %d reachable victim places" % (seed, len(truth)))
    w.comment = ("Random rescue arena, seed %d (%g x %g m, %d victims): written by worlds/random_arena.py %d; "
                 "rerun it, do not edit this file.\n     " % (seed, arena.width, arena.height, len(truth), seed)
                 + "\n     ".join(arena.features))
    return w, arena, truth


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("seed", type=int)
    p.add_argument("--out", help="the world file to write (default out/arenas/arena_SEED.world)")
    p.add_argument("--describe", action="store_true", help="print what the seed gives; write nothing")
    p.add_argument("--png", help="also draw the arena from above into this PNG")
    a = p.parse_args(argv)
    if a.seed < 0:
        p.error("seed must be >= 0")
    w, arena, truth = generate(a.seed)
    if a.describe:
        print(w.comment)
        return 0
    out = a.out or os.path.join(ROOT, "out", "arenas", "arena_%d.world" % a.seed)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    # model:// is resolved beside the world file: link the arena's models there.
    models = os.path.join(os.path.dirname(os.path.abspath(out)), "models")
    if not os.path.exists(models):
        os.symlink(os.path.join(HERE, "models"), models)
    w.write(out)
    if a.png:
        draw(w, arena, a.png)
    print("random_arena: seed %d: %g x %g m, %d victims, %s" % (a.seed, arena.width, arena.height, len(truth), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
