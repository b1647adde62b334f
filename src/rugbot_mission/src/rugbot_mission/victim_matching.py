"""Reported victims against the simulator's true ones: each true victim is matched to at most one
report, nearest first, within `max_error`; a report matched to nothing is a false report."""
import math


def match(reported, truth, max_error=0.5):
    """reported: [(id, x, y)] in the world frame; truth: [(id, name, x, y)].
    Returns {report id: (true id, name, error [m])} for the matched reports."""
    pairs = sorted((math.hypot(rx - tx, ry - ty), rid, tid, name)
                   for rid, rx, ry in reported for tid, name, tx, ty in truth)
    matched, used = {}, set()
    for err, rid, tid, name in pairs:
        if err > max_error:
            break
        if rid in matched or tid in used:
            continue
        matched[rid] = (tid, name, err)
        used.add(tid)
    return matched
