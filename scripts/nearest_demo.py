#!/usr/bin/env python3
"""Do test attempts fail where no demonstration went? Success against the distance from a test
attempt's start to the nearest start of a learned demonstration (a successful training attempt
of the same run) towards the same target.

    scripts/nearest_demo.py OUT [STUDY]   (a sweep's --out and a study, default d40_nohyp,
                                           or one run's --out)

Prints, per test phase, the success in 3 mm bins of that distance (the last bin open-ended).
"""
import csv
import math
import os

from sweep_runs import from_argv

BIN_MM, BINS = 3, 5


def main():
    study, runs = from_argv(__doc__)
    table = {}  # (phase, bin) -> [successes, attempts]
    for run in runs:
        with open(os.path.join(run, "attempts.csv")) as f:
            rows = list(csv.DictReader(f))
        demos = [r for r in rows if r["phase"] == "train" and r["success"] == "1"]
        for r in rows:
            if r["phase"].startswith("train"):
                continue
            same = [d for d in demos if d["target"] == r["target"]]
            if not same:
                continue
            x, y = float(r["start_x"]), float(r["start_y"])
            nearest = min(math.hypot(x - float(d["start_x"]), y - float(d["start_y"])) for d in same)
            cell = table.setdefault((r["phase"], min(int(nearest * 1000 / BIN_MM), BINS - 1)), [0, 0])
            cell[0] += r["success"] == "1"
            cell[1] += 1
    print(f"{study}, {len(runs)} runs: success by the distance to the nearest demonstration "
          "start towards the same target")
    for phase in sorted({p for p, _ in table}):
        cells = []
        for b in range(BINS):
            k, n = table.get((phase, b), [0, 0])
            span = f"{b * BIN_MM}-{(b + 1) * BIN_MM}" if b < BINS - 1 else f">={b * BIN_MM}"
            cells.append(f"{span} mm: {k}/{n}" + (f" = {100 * k / n:.0f} %" if n else ""))
        print(f"  {phase}: " + "; ".join(cells))


if __name__ == "__main__":
    main()
