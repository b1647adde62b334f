"""Ground-truth relations for a SLAM log recorded in the simulator, in the format of the Freiburg
benchmark's files (Kuemmerle et al. 2009: `t1 t2 x y z roll pitch yaw`, the pose at t2 in the
frame of the pose at t1), so that slam_bench and scripts/relation-errors score a simulated log as
they score a real one. Both of the benchmark's kinds are written: local relations between
keyframes a short way apart, and global ones between visits of the same place a minute or more
apart (slam_bench tells them apart by their span, 30 s)."""
import bisect
import math
import os


def relative(a, b):
    """The pose b = (x, y, yaw) in the frame of the pose a."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (c * dx + s * dy, -s * dx + c * dy, math.remainder(b[2] - a[2], 2 * math.pi))


def interpolate(times, poses, t):
    """The pose at t, linear between the two poses around it; None outside [times[0], times[-1]]."""
    if not times or t < times[0] or t > times[-1]:
        return None
    i = bisect.bisect_left(times, t)
    if times[i] == t or i == 0:
        return poses[i]
    t0, t1 = times[i - 1], times[i]
    f = (t - t0) / (t1 - t0)
    a, b = poses[i - 1], poses[i]
    return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * math.remainder(b[2] - a[2], 2 * math.pi))


def keyframes(stamps, poses, step=0.5, turn=0.5):
    """Indices of the scans where the robot has moved `step` [m] or turned `turn` [rad] since the
    last keyframe (the first scan is one)."""
    keys = [0] if poses else []
    for i in range(1, len(poses)):
        d = relative(poses[keys[-1]], poses[i])
        if math.hypot(d[0], d[1]) >= step or abs(d[2]) >= turn:
            keys.append(i)
    return keys


def relations(stamps, poses, step=0.5, turn=0.5, neighbours=2, revisit_after=60.0, revisit_radius=1.0,
              revisit_turn=math.pi, revisit_spacing=2.0):
    """(t1, t2, (x, y, yaw)) for the scans at `stamps` [s] whose true poses are `poses`.

    Local: each keyframe to each of its next `neighbours` keyframes. Global: a keyframe to the
    nearest keyframe of an earlier visit at least `revisit_after` [s] before it, within
    `revisit_radius` [m] and `revisit_turn` [rad] (by default any heading: ground truth needs no
    overlap of the two scans, and a pass the other way tests the map as much): where the robot passes again; one such relation
    each `revisit_spacing` [m] of a pass, so a long revisit does not outweigh the rest."""
    keys = keyframes(stamps, poses, step, turn)
    out = []
    for n, i in enumerate(keys):
        for j in keys[n + 1:n + 1 + neighbours]:
            out.append((stamps[i], stamps[j], relative(poses[i], poses[j])))
    last = None  # the pose of the last revisit related
    for n, j in enumerate(keys):
        if last is not None and math.hypot(poses[j][0] - last[0], poses[j][1] - last[1]) < revisit_spacing:
            continue
        best = None
        for i in keys[:n]:
            if stamps[j] - stamps[i] < revisit_after:
                break
            d = relative(poses[i], poses[j])
            r = math.hypot(d[0], d[1])
            if r <= revisit_radius and abs(d[2]) <= revisit_turn and (best is None or r < best[0]):
                best = (r, i, d)
        if best is not None:
            out.append((stamps[best[1]], stamps[j], best[2]))
            last = poses[j]
    out.sort(key=lambda r: (r[0], r[1]))
    return out


def write_relations(path, rels):
    """Writes the file whole or not at all (a temporary file renamed): a reader never sees half."""
    tmp = path + ".part"
    with open(tmp, "w") as f:
        for t1, t2, (x, y, yaw) in rels:
            f.write("%.6f %.6f %.6f %.6f 0.000000 0.000000 0.000000 %.6f\n" % (t1, t2, x, y, yaw))
    os.replace(tmp, path)
