#!/usr/bin/env python3
"""A PNG of a saved map (map_server's PGM + YAML) with a trajectory (TUM) drawn on it.

usage: map_picture.py MAP.yaml OUT.png [--trajectory T.tum] [--scale S]

The unknown border is trimmed (a margin of 1 m kept); free space is white, walls black, unknown
grey; the trajectory is a blue line, its start a green and its end a red dot. --scale enlarges
small maps (nearest neighbour, so cells stay sharp).
"""
import argparse
import os
import sys

import numpy as np
import yaml
from PIL import Image, ImageDraw


def load_map(yaml_path):
    with open(yaml_path) as f:
        meta = yaml.safe_load(f)
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise ValueError("%s: no '%s'" % (yaml_path, key))
    image = meta["image"]
    if not os.path.isabs(image):
        image = os.path.join(os.path.dirname(os.path.abspath(yaml_path)), image)
    cells = np.array(Image.open(image).convert("L"))
    return cells, float(meta["resolution"]), meta["origin"]


def load_tum(path):
    poses = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split()
            if len(fields) != 8:
                raise ValueError("%s:%d: a TUM line has 8 fields, this one %d" % (path, n, len(fields)))
            poses.append((float(fields[1]), float(fields[2])))
    return poses


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map_yaml")
    ap.add_argument("out_png")
    ap.add_argument("--trajectory")
    ap.add_argument("--scale", type=int, default=1)
    a = ap.parse_args()
    try:
        cells, res, origin = load_map(a.map_yaml)
        path = load_tum(a.trajectory) if a.trajectory else []
    except (OSError, ValueError, yaml.YAMLError) as e:
        sys.exit("map_picture: %s" % e)
    height = cells.shape[0]
    # map_server's PGM: 254 free, 0 occupied, 205 unknown (the row 0 is the top, y grows upwards).
    rgb = np.full(cells.shape + (3,), 180, np.uint8)
    rgb[cells >= 250] = (255, 255, 255)
    rgb[cells <= 50] = (0, 0, 0)
    known = np.argwhere((cells >= 250) | (cells <= 50))
    if known.size == 0:
        sys.exit("map_picture: %s has no known cell" % a.map_yaml)
    margin = int(round(1.0 / res))
    r0, c0 = np.maximum(known.min(axis=0) - margin, 0)
    r1, c1 = np.minimum(known.max(axis=0) + margin + 1, cells.shape)
    img = Image.fromarray(rgb[r0:r1, c0:c1])
    s = max(1, a.scale)
    if s > 1:
        img = img.resize((img.width * s, img.height * s), Image.NEAREST)
    draw = ImageDraw.Draw(img)

    def pixel(x, y):
        col = (x - origin[0]) / res - c0
        row = height - 1 - (y - origin[1]) / res - r0
        return (col + 0.5) * s, (row + 0.5) * s

    if path:
        pts = [pixel(x, y) for x, y in path]
        draw.line(pts, fill=(40, 90, 220), width=max(1, s))
        for (px, py), colour in ((pts[0], (0, 170, 0)), (pts[-1], (220, 0, 0))):
            r = 3 * s
            draw.ellipse((px - r, py - r, px + r, py + r), fill=colour)
    img.save(a.out_png)
    print("map_picture: %s (%d x %d px, %.2f m a pixel)%s" % (a.out_png, img.width, img.height, res / s,
                                                             ", %d poses" % len(path) if path else ""))


if __name__ == "__main__":
    main()
