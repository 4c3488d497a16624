#!/usr/bin/env python3
"""Where the hand is when the robot stops short: the numbers of docs/reproduction.md's
"What condition 1's stops are".

    scripts/stop_geometry.py out/paper                 # d40_nohyp: conditions 1 and 2
    scripts/stop_geometry.py out/paper d20_nohyp       # another study of a sweep
    scripts/stop_geometry.py out/c1                    # one run

Per test phase (takeover_s set): the palm's position relative to the cube, along the line
from the cube to its target (negative: behind the cube) and across it, `BEFORE` s before
the end of each attempt the robot stopped short and of each success; and the cube's
distance from its target then (all medians and quartiles, mm; trajectories.csv). A palm
level with the cube and off to its side is a push that lost the cube.
"""
import csv
import math
import os
import statistics

from sweep_runs import from_argv

BEFORE = 1.0


def geometry(rows, target, t):
    """(along, across, cube to target) in mm at the row nearest time t."""
    r = min(rows, key=lambda q: abs(float(q["t"]) - t))
    tx, ty = float(r[f"pushing.target.{target}_x"]), float(r[f"pushing.target.{target}_y"])
    cx, cy = float(r["pushing.cube_x"]), float(r["pushing.cube_y"])
    hx, hy = float(r["hand_x"]) - cx, float(r["hand_y"]) - cy
    way = math.hypot(tx - cx, ty - cy)
    ux, uy = (tx - cx) / way, (ty - cy) / way
    return 1000 * (hx * ux + hy * uy), 1000 * (uy * hx - ux * hy), 1000 * way


def summary(values):
    q = statistics.quantiles(values, n=4) if len(values) > 1 else values * 3
    return f"{statistics.median(values):.0f} ({q[0]:.0f} to {q[2]:.0f})"


def main():
    study, runs = from_argv(__doc__)
    found = {}  # (phase, kind) -> [(along, across, way)]
    for run in runs:
        ends = {}
        with open(os.path.join(run, "attempts.csv")) as f:
            for r in csv.DictReader(f):
                if not r["takeover_s"] or not r["target"]:
                    continue
                if r["reason"].startswith("robot stopped"):
                    ends[int(r["attempt"])] = (r["phase"], "stopped", r["target"],
                                               float(r["stopped_at_s"]))
                elif r["success"] == "1":
                    ends[int(r["attempt"])] = (r["phase"], "success", r["target"],
                                               float(r["duration_s"]))
        rows = {}
        with open(os.path.join(run, "trajectories.csv")) as f:
            for r in csv.DictReader(f):
                if int(r["attempt"]) in ends:
                    rows.setdefault(int(r["attempt"]), []).append(r)
        for a, (phase, kind, target, end) in ends.items():
            found.setdefault((phase, kind), []).append(geometry(rows[a], target, end - BEFORE))
    print(f"{study} ({len(runs)} runs): the palm relative to the cube {BEFORE:g} s before the end, "
          "mm, median (quartiles); along the line to the target (negative: behind), across it")
    for (phase, kind), g in sorted(found.items()):
        print(f"  {phase}, {kind} ({len(g)}): along {summary([x[0] for x in g])}, "
              f"|across| {summary([abs(x[1]) for x in g])}, "
              f"cube to target {summary([x[2] for x in g])}")


if __name__ == "__main__":
    main()
