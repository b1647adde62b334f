#!/usr/bin/env python3
"""The mission suite's table (Markdown) from its arenas' folders, each with arena.world and the
mission's scorecard.yaml: per arena and in total, with the issue's targets checked in the total.
    scripts/suite_table.py out/suite/seed_*"""
import os
import sys

import yaml

COLUMNS = ["seed", "arena", "victims found", "false reports", "decoys reported", "falls (harmless drops)", "collisions (step contacts)",
           "interventions", "coverage", "sim min"]


def row(folder):
    seed = os.path.basename(folder.rstrip("/")).replace("seed_", "")
    path = os.path.join(folder, "scorecard.yaml")
    if not os.path.exists(path):
        return seed, None
    with open(path) as f:
        return seed, yaml.safe_load(f)


def main(folders):
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    total = dict(reachable=0, found=0, false=0, decoys=0, falls=0, drops=0, collisions=0, interventions=0, coverage=[], minutes=[],
                 failed=[], missions=0, max_interventions=0)
    for folder in folders:
        seed, card = row(folder)
        if card is None:
            lines.append("| %s | mission failed (see %s/run.log) |%s" % (seed, folder, " |" * (len(COLUMNS) - 2)))
            total["failed"].append(seed)
            continue
        v = card["victims"]
        size = ""
        world = os.path.join(folder, "arena.world")
        if os.path.exists(world):
            with open(world) as f:
                head = f.read(400)
            size = head.split("(")[1].split(",")[0] if "(" in head else ""
        missed = "" if v["found_reachable"] == v["reachable"] else " (missed %s)" % ", ".join(v["missed"])
        lines.append("| %s | %s | %d of %d%s | %d | %d | %d (%d) | %d (%d) | %d | %.0f %% | %.1f |" % (
            seed, size, v["found_reachable"], v["reachable"], missed, v["false_reports"], len(v["decoys_reported"]),
            card["falls"], card.get("harmless_drops", 0), card["collisions"], card.get("step_contacts", 0), card["operator_interventions"],
            100 * card["coverage"]["final"], card["sim_time_s"] / 60.0))
        total["missions"] += 1
        total["reachable"] += v["reachable"]
        total["found"] += v["found_reachable"]
        total["false"] += v["false_reports"]
        total["decoys"] += len(v["decoys_reported"])
        total["falls"] += card["falls"]
        total["drops"] += card.get("harmless_drops", 0)
        total["collisions"] += card["collisions"]
        total["interventions"] += card["operator_interventions"]
        total["max_interventions"] = max(total["max_interventions"], card["operator_interventions"])
        total["coverage"].append(card["coverage"]["final"])
        total["minutes"].append(card["sim_time_s"] / 60.0)
    n = max(total["missions"], 1)
    share = total["found"] / max(total["reachable"], 1)
    lines.append("| **all %d** | | **%d of %d (%.0f %%)** | %d (%.2f a mission) | %d | %d (%d) | %d | %d (at most %d) | %.0f %% mean, %.0f %% least | %.1f most |" % (
        total["missions"], total["found"], total["reachable"], 100 * share, total["false"], total["false"] / n,
        total["decoys"], total["falls"], total["drops"], total["collisions"], total["interventions"], total["max_interventions"],
        100 * sum(total["coverage"]) / n, 100 * min(total["coverage"] or [0]), max(total["minutes"] or [0])))
    targets = [
        ("reachable victims found >= 90 %", share >= 0.9),
        ("false reports <= 0.1 a mission", total["false"] / n <= 0.1),
        ("no decoy reported", total["decoys"] == 0),
        ("0 falls", total["falls"] == 0),
        ("<= 1 operator intervention a mission", total["max_interventions"] <= 1),
        ("coverage >= 85 % in every mission", min(total["coverage"] or [0]) >= 0.85),
        ("every mission ran", not total["failed"]),
    ]
    lines.append("")
    lines.append("targets: " + ", ".join("%s %s" % (name, "met" if ok else "NOT met") for name, ok in targets))
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
