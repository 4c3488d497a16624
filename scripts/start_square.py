#!/usr/bin/env python3
"""Success by where the cube started: the numbers of docs/reproduction.md's "Where in the
start square the attempts fail" (the picture is `hebbsim report`'s starts.png).

    scripts/start_square.py out/paper               # d40_nohyp: conditions 1 and 2
    scripts/start_square.py out/paper d20_nohyp     # another study of a sweep
    scripts/start_square.py out/c1                  # one run

Per test phase (one without learning: takeover_s set): success in each third of the start
square along x (near the robot, middle, far), with the failures that were the robot
stopping, how far the failed attempts moved the cube and how many never touched it (moved
< 2 mm); then success in each quarter of the attempts ordered by the distance from the
cube's start to its target's centre (read from trajectories.csv).
"""
import csv
import math
import os
import statistics

from sweep_runs import from_argv


def target_centres(run):
    with open(os.path.join(run, "trajectories.csv")) as f:
        row = next(csv.DictReader(f))
    centres = {}
    for key in row:
        if ".target." in key and key.endswith("_x"):
            name = key.split(".target.")[1][:-2]
            centres[name] = (float(row[key]), float(row[key[:-2] + "_y"]))
    return centres


def main():
    study, runs = from_argv(__doc__)
    phases = {}
    for run in runs:
        centres = target_centres(run)
        with open(os.path.join(run, "attempts.csv")) as f:
            for r in csv.DictReader(f):
                if not r["takeover_s"] or not r["start_x"]:
                    continue  # a demonstration, or a task without a start square
                start = (float(r["start_x"]), float(r["start_y"]))
                end = (float(r["end_x"]), float(r["end_y"]))
                phases.setdefault(r["phase"], []).append({
                    "ahead": -1000 * start[0],
                    "way": 1000 * math.dist(start, centres[r["target"]]),
                    "success": r["success"] == "1",
                    "stopped": r["reason"].startswith("robot stopped"),
                    "moved": 1000 * math.dist(start, end),
                })
    for phase, rows in phases.items():
        lo, hi = min(r["ahead"] for r in rows), max(r["ahead"] for r in rows)
        cuts = (lo + (hi - lo) / 3, lo + 2 * (hi - lo) / 3)
        print(f"{phase} ({len(runs)} runs, {len(rows)} attempts)")
        for name, keep in (("near", lambda a: a < cuts[0]),
                           ("middle", lambda a: cuts[0] <= a < cuts[1]),
                           ("far", lambda a: a >= cuts[1])):
            part = [r for r in rows if keep(r["ahead"])]
            failed = [r for r in part if not r["success"]]
            moved = statistics.median(r["moved"] for r in failed) if failed else float("nan")
            print(f"  {name:6s} third: {sum(r['success'] for r in part)}/{len(part)}; failures: "
                  f"{sum(r['stopped'] for r in failed)} of {len(failed)} stopped, cube moved "
                  f"median {moved:.0f} mm, {sum(r['moved'] < 2 for r in failed)} untouched")
        rows = sorted(rows, key=lambda r: r["way"])
        n = len(rows)
        quarters = [rows[i * n // 4:(i + 1) * n // 4] for i in range(4)]
        print("  by the way to the target: " + ", ".join(
            f"{q[0]['way']:.0f}-{q[-1]['way']:.0f} mm {sum(r['success'] for r in q)}/{len(q)}"
            for q in quarters if q))


if __name__ == "__main__":
    main()
