"""The boxes of an SDF world that cut a horizontal plane, as 2D rectangles, for checks of maps
against the world (models' and includes' collision boxes; includes resolve model:// under the
world's models/ folder)."""
import math
import os
import xml.etree.ElementTree as ET


def _pose(text):
    v = [float(x) for x in (text or "0 0 0 0 0 0").split()]
    return v + [0.0] * (6 - len(v))


def _compose(a, b):
    """a * b for poses (x, y, z, yaw) (roll and pitch are zero in these worlds)."""
    c, s = math.cos(a[3]), math.sin(a[3])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2], a[3] + b[3])


def _boxes_of(model, pose):
    for link in model.findall("link"):
        lp = _pose(link.findtext("pose"))
        link_pose = _compose(pose, (lp[0], lp[1], lp[2], lp[5]))
        for col in link.findall("collision"):
            size = col.find("geometry/box/size")
            if size is None:
                continue
            cp = _pose(col.findtext("pose"))
            yield _compose(link_pose, (cp[0], cp[1], cp[2], cp[5])), [float(x) for x in size.text.split()]


def _all_boxes(world_file):
    """[(centre (x, y, z, yaw), size)] of every collision box of the world's models and includes."""
    root = ET.parse(world_file).getroot().find("world")
    models_dir = os.path.join(os.path.dirname(world_file), "models")
    found = []
    for model in root.findall("model"):
        p = _pose(model.findtext("pose"))
        found += list(_boxes_of(model, (p[0], p[1], p[2], p[5])))
    for inc in root.findall("include"):
        uri = inc.findtext("uri", "")
        path = os.path.join(models_dir, uri.replace("model://", ""), "model.sdf")
        if not os.path.exists(path):
            continue
        p = _pose(inc.findtext("pose"))
        for model in ET.parse(path).getroot().findall("model"):
            found += list(_boxes_of(model, (p[0], p[1], p[2], p[5])))
    return found


def rectangles(world_file, height):
    """[(cx, cy, yaw, half_x, half_y)] of the boxes whose vertical extent contains `height`."""
    return [(c[0], c[1], c[3], s[0] / 2, s[1] / 2) for c, s in _all_boxes(world_file)
            if c[2] - s[2] / 2 <= height <= c[2] + s[2] / 2]


def ground_height(world_file):
    """[m] The height of the world's ground planes (the highest of them); None without one."""
    root = ET.parse(world_file).getroot().find("world")
    heights = []
    for model in root.findall("model"):
        p = _pose(model.findtext("pose"))
        for link in model.findall("link"):
            lp = _pose(link.findtext("pose"))
            if any(col.find("geometry/plane") is not None for col in link.findall("collision")):
                heights.append(p[2] + lp[2])
    return max(heights) if heights else None


def floor_rectangles(world_file, lowest=-0.05, highest=0.25):
    """[(cx, cy, yaw, half_x, half_y)] of the boxes whose top lies within [lowest, highest] [m]: the
    floor slabs of a world whose ground plane lies lower (a ditch or a drop is where none is),
    with the decks, steps and debris on them."""
    return [(c[0], c[1], c[3], s[0] / 2, s[1] / 2) for c, s in _all_boxes(world_file)
            if lowest <= c[2] + s[2] / 2 <= highest]


def distance(rects, x, y):
    """Distance [m] from (x, y) to the nearest rectangle (0 inside one)."""
    best = float("inf")
    for cx, cy, yaw, hx, hy in rects:
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly = c * (x - cx) + s * (y - cy), -s * (x - cx) + c * (y - cy)
        best = min(best, math.hypot(max(abs(lx) - hx, 0.0), max(abs(ly) - hy, 0.0)))
    return best


def _plugins(element):
    return {p.get("filename") for p in element.findall("plugin")}


def heat_sources(world_file):
    """[(name, x, y)] of the models that are warm but no victim (a rugbot_thermal plugin and no
    rugbot_victim one, on the model or, for an include without its own, in the model's file):
    the decoys a mission must not report."""
    root = ET.parse(world_file).getroot().find("world")
    models_dir = os.path.join(os.path.dirname(world_file), "models")
    found = []
    for model in root.findall("model"):
        if _plugins(model) >= {"rugbot_thermal"} and "rugbot_victim" not in _plugins(model):
            p = _pose(model.findtext("pose"))
            found.append((model.get("name"), p[0], p[1]))
    for inc in root.findall("include"):
        plugins = _plugins(inc)
        if not plugins:
            path = os.path.join(models_dir, inc.findtext("uri", "").replace("model://", ""), "model.sdf")
            if os.path.exists(path):
                for model in ET.parse(path).getroot().findall("model"):
                    plugins |= _plugins(model)
        if "rugbot_thermal" in plugins and "rugbot_victim" not in plugins:
            p = _pose(inc.findtext("pose"))
            found.append((inc.findtext("name", ""), p[0], p[1]))
    return found


def driven_on(world_file, max_top=0.15, max_slope_deg=20.0):
    """Names of the world's top-level models the robot drives onto rather than into: every box
    of theirs tops out at `max_top` [m] or less (10 cm decks, step fields, rubble, the 15 cm steps
    the Rugbot climbs) or lies inclined like a ramp (pitch or roll up to `max_slope_deg`). A
    track touching one of them side-on is climbing, not a collision."""
    root = ET.parse(world_file).getroot().find("world")
    names = set()
    for model in root.findall("model"):
        p = _pose(model.findtext("pose"))
        boxes, ok = 0, True
        for link in model.findall("link"):
            lp = _pose(link.findtext("pose"))
            for col in link.findall("collision"):
                size = col.find("geometry/box/size")
                if size is None:
                    ok = False
                    continue
                sx, sy, sz = [float(v) for v in size.text.split()]
                roll, pitch = abs(p[3] + lp[3]), abs(p[4] + lp[4])
                if 1e-6 < max(roll, pitch) <= math.radians(max_slope_deg):
                    boxes += 1
                    continue  # a ramp's slab
                top = p[2] + lp[2] + sz / 2
                boxes += 1
                ok = ok and top <= max_top + 1e-6
        if boxes and ok:
            names.add(model.get("name"))
    return names
