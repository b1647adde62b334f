"""The mission scorecard: what a mission log adds up to against the simulator's ground truth, as
a dict (written as YAML), a text summary, and two pictures (the map with the path and numbered
victims; coverage over time and the share of time per behaviour). ROS-free."""
import functools
import math
import threading

import numpy as np
import yaml

from rugbot_mission.victim_matching import match

# [m] Remark 3.2's h_u^f: "It is no problem for it to fall down up to 18 cm". A landing from no
# higher is a harmless drop (driving off a 10 cm deck), counted apart from the falls.
HARMLESS_FALL = 0.18


class Pose2D:
    def __init__(self, x=0.0, y=0.0, yaw=0.0):
        self.x, self.y, self.yaw = x, y, yaw

    def apply(self, x, y):
        """This pose applied to a point (numbers or numpy arrays)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * np.asarray(x) - s * np.asarray(y), self.y + s * np.asarray(x) + c * np.asarray(y)

    def compose(self, other):
        x, y = self.apply(other.x, other.y)
        return Pose2D(float(x), float(y), self.yaw + other.yaw)

    def inverse(self):
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(-c * self.x - s * self.y, s * self.x - c * self.y, -self.yaw)


class MissionLog:
    """What a mission records; filled by the mission node (or by hand in tests)."""

    def __init__(self, world, start, duration):
        self.world = world
        self.start = start              # Pose2D, world frame
        self.duration = duration        # [s] planned
        self.t_start = self.t_end = 0.0  # [s] sim time
        self.path = []                  # [(t, x, y)] ground truth, world frame
        self.events = []                # [(t, kind, what, x, y, height)] kind: collision, fall, tip-over; where the
                                        # robot was; height [m] of a fall (0 otherwise)
        self.behaviour_time = {}        # behaviour -> [s] it won
        self.stuck_time = 0.0           # [s] with Stuck raised
        self.coverage = []              # [(t, share of the reachable area)]
        self.interventions = []         # [(t, what)] the operator acting on the autonomy
        self.answers = []               # [(t, victim id, accepted)]
        self.reports = []               # [(id, state name, map x, map y)] the victims at the end
        self.truth_victims = []         # [(id, name, x, y)] world frame
        self.unreachable = set()        # names of true victims the robot's body cannot come near
        self.decoys = []                # [(name, x, y)] heat sources that are not victims, world frame
        self.driven_on = set()          # models the robot climbs (steps, decks, ramps): touching one is no collision
        self.world_from_map = Pose2D()  # where the map frame lies in the world
        self.reachable_area = 0.0       # [m^2]
        self.ended_because = ""


def path_length(path):
    return sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(path, path[1:]))


def is_fall(event, harmless_fall=HARMLESS_FALL):
    """A tip-over, or a landing from higher than the robot takes without harm."""
    return event[1] == "tip-over" or (event[1] == "fall" and event[5] > harmless_fall)


def compute(log, max_error=0.5, harmless_fall=HARMLESS_FALL):
    """The scorecard as a plain dict (YAML-ready)."""
    reports = []
    world_xy = {}
    for vid, state, mx, my in log.reports:
        wx, wy = log.world_from_map.apply(mx, my)
        world_xy[vid] = (float(wx), float(wy))
    matched = match([(vid, x, y) for vid, (x, y) in world_xy.items()], log.truth_victims, max_error)
    for vid, state, mx, my in log.reports:
        m = matched.get(vid)
        reports.append({
            "id": int(vid), "state": state,
            "map": [round(float(mx), 3), round(float(my), 3)],
            "world": [round(world_xy[vid][0], 3), round(world_xy[vid][1], 3)],
            "matched": m[1] if m else None,
            "error_m": round(m[2], 3) if m else None,
        })
    errors = [m[2] for m in matched.values()]
    found_names = {m[1] for m in matched.values()}
    reachable = [name for _, name, _, _ in log.truth_victims if name not in log.unreachable]
    # A false report within max_error of a heat source that is no victim: the decoy was reported.
    decoys_reported = sorted({name for name, dx, dy in log.decoys for r in reports
                              if r["matched"] is None and math.hypot(r["world"][0] - dx, r["world"][1] - dy) <= max_error})
    driven = max(log.t_end - log.t_start, 1e-9)
    total_behaviour = sum(log.behaviour_time.values()) or 1.0
    final_coverage = log.coverage[-1][1] if log.coverage else 0.0
    return {
        "world": log.world,
        "ended": log.ended_because,
        "sim_time_s": round(driven, 1),
        "victims": {
            "true": len(log.truth_victims),
            "found": len(matched),
            "reachable": len(reachable),
            "found_reachable": sum(1 for name in reachable if name in found_names),
            "false_reports": len(log.reports) - len(matched),
            "decoys_reported": decoys_reported,
            "mean_error_m": round(sum(errors) / len(errors), 3) if errors else None,
            "max_error_m": round(max(errors), 3) if errors else None,
            "within_m": max_error,
            "missed": sorted(name for tid, name, _, _ in log.truth_victims if name not in found_names),
            "unreachable": sorted(log.unreachable),
            "reports": reports,
        },
        "coverage": {
            "final": round(final_coverage, 3),
            "reachable_area_m2": round(log.reachable_area, 2),
            "over_time": [[round(t - log.t_start, 1), round(c, 3)] for t, c in log.coverage],
        },
        "path_length_m": round(path_length(log.path), 2),
        "falls": sum(1 for e in log.events if is_fall(e, harmless_fall)),
        "harmless_drops": sum(1 for e in log.events if e[1] == "fall" and not is_fall(e, harmless_fall)),
        "harmless_fall_m": harmless_fall,
        "collisions": sum(1 for e in log.events if e[1] == "collision" and e[2].split("::")[0] not in log.driven_on),
        "step_contacts": sum(1 for e in log.events if e[1] == "collision" and e[2].split("::")[0] in log.driven_on),
        "events": ["%.1f s %s %s%s at (%.2f, %.2f)" % (t - log.t_start, kind, what, " %.3f m" % h if kind == "fall" else "", x, y)
                   for t, kind, what, x, y, h in log.events],
        "time_stuck_s": round(log.stuck_time, 1),
        "operator_interventions": len(log.interventions),
        "interventions": ["%.1f s %s" % (t - log.t_start, what) for t, what in log.interventions],
        "victim_answers": len(log.answers),
        "behaviour_share": {k: round(v / total_behaviour, 3) for k, v in sorted(log.behaviour_time.items())},
    }


def team_compute(cards, merged, truth_victims, coverage, coverage_by_robot, max_error=0.5):
    """The team's scorecard from each robot's (compute()), the merged victims list [(id, state,
    world x, world y)] and the team's coverage (the union of the robots' maps). A merged report
    that is unmatched but within `max_error` of a victim another report matched is a duplicate:
    one victim seen by two robots that the merging left as two."""
    matched = match([(vid, x, y) for vid, _, x, y in merged], truth_victims, max_error)
    matched_truth = {m[0] for m in matched.values()}
    reports, duplicates = [], 0
    for vid, state, x, y in merged:
        m = matched.get(vid)
        if m is None and any(math.hypot(x - tx, y - ty) <= max_error for tid, _, tx, ty in truth_victims if tid in matched_truth):
            duplicates += 1
        reports.append({"id": int(vid), "state": state, "world": [round(float(x), 3), round(float(y), 3)],
                        "matched": m[1] if m else None, "error_m": round(m[2], 3) if m else None})
    return {
        "robots": sorted(cards),
        "sim_time_s": max(c["sim_time_s"] for c in cards.values()),
        "victims": {
            "true": len(truth_victims),
            "found": len(matched),
            "found_by_robot": {r: c["victims"]["found"] for r, c in sorted(cards.items())},
            "duplicates": duplicates,
            "false_reports": len(merged) - len(matched),
            "within_m": max_error,
            "missed": sorted(name for tid, name, _, _ in truth_victims if tid not in matched_truth),
            "reports": reports,
        },
        "coverage": {"team": round(coverage, 3), "by_robot": {r: round(c, 3) for r, c in sorted(coverage_by_robot.items())}},
        "falls": sum(c["falls"] for c in cards.values()),
        "collisions": sum(c["collisions"] for c in cards.values()),
        "operator_interventions": sum(c["operator_interventions"] for c in cards.values()),
    }


def team_summary(card):
    v, c = card["victims"], card["coverage"]
    by = ", ".join("%s %d" % (r, n) for r, n in v["found_by_robot"].items())
    return "\n".join([
        "team scorecard: %s, %.0f sim s" % (" + ".join(card["robots"]), card["sim_time_s"]),
        "  victims found %d of %d within %.1f m (alone: %s), duplicates %d, false reports %d%s" % (
            v["found"], v["true"], v["within_m"], by, v["duplicates"], v["false_reports"],
            ", missed " + ", ".join(v["missed"]) if v["missed"] else ""),
        "  coverage %.0f %% together (%s)" % (100 * c["team"], ", ".join("%s %.0f %%" % (r, 100 * x) for r, x in c["by_robot"].items())),
        "  falls %d, collisions %d, operator interventions %d" % (card["falls"], card["collisions"], card["operator_interventions"]),
    ])


def summary(card):
    """The scorecard in a few lines for the terminal."""
    v, c = card["victims"], card["coverage"]
    lines = [
        "scorecard: %s, %.0f sim s (%s)" % (card["world"], card["sim_time_s"], card["ended"]),
        "  victims found %d of %d within %.1f m (mean error %s m), false reports %d%s%s%s" % (
            v["found"], v["true"], v["within_m"], v["mean_error_m"], v["false_reports"],
            ", decoys reported " + ", ".join(v["decoys_reported"]) if v["decoys_reported"] else "",
            ", missed " + ", ".join(v["missed"]) if v["missed"] else "",
            " (unreachable: " + ", ".join(v["unreachable"]) + ")" if v["unreachable"] else ""),
        "  coverage %.0f %% of %.1f m^2 reachable, path %.1f m" % (100 * c["final"], c["reachable_area_m2"], card["path_length_m"]),
        "  falls %d (and %d harmless drops of %.0f cm or less), collisions %d (and %d touches of steps and ramps it "
        "climbs), stuck %.0f s, operator interventions %d, victim answers %d" % (
            card["falls"], card["harmless_drops"], 100 * card["harmless_fall_m"], card["collisions"], card["step_contacts"],
            card["time_stuck_s"], card["operator_interventions"], card["victim_answers"]),
        "  behaviours: " + ", ".join("%s %.0f %%" % (k, 100 * s) for k, s in card["behaviour_share"].items()),
    ]
    return "\n".join(lines)


def write_yaml(card, path):
    with open(path, "w") as f:
        yaml.safe_dump(card, f, sort_keys=False, default_flow_style=None)


# pyplot and its mathtext parser keep global state: a team's missions finish in their own
# threads at the same sim time, and two pictures drawn at once failed to parse "m$^2$".
_PLOT_LOCK = threading.Lock()


def _one_at_a_time(draw):
    @functools.wraps(draw)
    def locked(*args, **kwargs):
        with _PLOT_LOCK:
            return draw(*args, **kwargs)
    return locked


@_one_at_a_time
def plot(card, path):
    """Coverage over time and the share of time per behaviour."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    over = card["coverage"]["over_time"]
    a.plot([t / 60.0 for t, _ in over], [100 * c for _, c in over], color="tab:blue")
    a.set_xlabel("sim time [min]")
    a.set_ylabel("reachable area mapped [%]")
    a.set_ylim(0, 100)
    a.grid(True, alpha=0.3)
    a.set_title("coverage: %.0f %% of %.1f m$^2$" % (100 * card["coverage"]["final"], card["coverage"]["reachable_area_m2"]))
    share = card["behaviour_share"]
    b.barh(list(share.keys()), [100 * s for s in share.values()], color="tab:orange")
    b.set_xlabel("time won [%]")
    v = card["victims"]
    b.set_title("victims %d/%d, false %d, falls %d, collisions %d" % (
        v["found"], v["true"], v["false_reports"], card["falls"], card["collisions"]))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _map_figsize(limits, width=10.0):
    """A figure as wide as `width` inches and as high as the map's shape needs, so that a long
    site (the team site is 48 x 6 m) fills the picture instead of a strip across its middle."""
    if limits is None:
        return (8.0, 7.0)
    aspect = (limits[3] - limits[2]) / max(limits[1] - limits[0], 1e-6)
    return (width, min(max(width * aspect + 1.2, 3.0), 9.0))  # + title and axis labels


@_one_at_a_time
def plot_map(grid, log, card, path, bounds=None):
    """The 2D map in the world frame with the driven path, the numbered reported victims and the
    true ones. `grid` is a coverage.MapGrid (or None); `bounds` (x0, x1, y0, y1) [m, world] crops
    the picture (default: what the map has seen)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if bounds is None and grid is not None and (grid.free | grid.occupied).any():
        rows, cols = np.nonzero(grid.free | grid.occupied)
        mx = grid.origin[0] + np.concatenate([cols, cols + 1]) * grid.resolution
        my = grid.origin[1] + np.concatenate([rows, rows + 1]) * grid.resolution
        wx, wy = log.world_from_map.apply(mx, my)
        bounds = (wx.min(), wx.max(), wy.min(), wy.max())
    limits = None
    if bounds is not None:
        xs = [bounds[0], bounds[1]] + [v[2] for v in log.truth_victims]
        ys = [bounds[2], bounds[3]] + [v[3] for v in log.truth_victims]
        limits = (min(xs) - 0.5, max(xs) + 0.5, min(ys) - 0.5, max(ys) + 0.5)
    fig, ax = plt.subplots(figsize=_map_figsize(limits))
    if grid is not None:
        rows, cols = grid.free.shape
        img = np.full(grid.free.shape, 0.75)
        img[grid.free] = 1.0
        img[grid.occupied] = 0.0
        # Each cell drawn where the map lies in the world (rotation included).
        jj, ii = np.meshgrid(np.arange(cols + 1), np.arange(rows + 1))
        wx, wy = log.world_from_map.apply(grid.origin[0] + jj * grid.resolution, grid.origin[1] + ii * grid.resolution)
        ax.pcolormesh(wx, wy, img, cmap="gray", vmin=0, vmax=1, shading="flat")
    if log.path:
        ax.plot([p[1] for p in log.path], [p[2] for p in log.path], color="tab:blue", lw=1.2, label="path (ground truth)")
        ax.plot(log.path[0][1], log.path[0][2], "o", color="tab:blue", ms=7)
    for tid, name, x, y in log.truth_victims:
        ax.plot(x, y, "x", color="tab:green", ms=12, mew=2.5)
        ax.annotate(name, (x, y), xytext=(6, -12), textcoords="offset points", color="tab:green", fontsize=8)
    for e in log.events:
        if e[1] != "fall" or is_fall(e, card["harmless_fall_m"]):
            ax.plot(e[3], e[4], "^", color="tab:red", ms=9)
    for r in card["victims"]["reports"]:
        x, y = r["world"]
        colour = "tab:red" if r["matched"] is None else "tab:orange"
        ax.add_patch(plt.Circle((x, y), 0.18, color=colour, alpha=0.8))
        ax.annotate(str(r["id"]), (x, y), ha="center", va="center", color="white", fontsize=9, weight="bold")
    if limits is not None:
        ax.set_xlim(limits[0], limits[1])
        ax.set_ylim(limits[2], limits[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("y [m] (world)")
    v = card["victims"]
    ax.set_title("%s: %d/%d victims (numbered; red = false), %.0f %% covered, %.1f m" % (
        card["world"], v["found"], v["true"], 100 * card["coverage"]["final"], card["path_length_m"]), fontsize=10)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
