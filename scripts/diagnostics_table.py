#!/usr/bin/env python3
"""The diagnostics table of docs/reproduction.md, from a finished diagnostics sweep.

    scripts/diagnostics_table.py out/diagnostics d40    # conditions 1 and 2 (+ random sphere)
    scripts/diagnostics_table.py out/diagnostics d20    # conditions 5 and 6
    scripts/diagnostics_table.py out/diagnostics hyp    # conditions 3 and 4 (those run)
    scripts/diagnostics_table.py out/diagnostics hyp20  # conditions 7 and 8 (those run)
    scripts/diagnostics_table.py out/diagnostics after  # condition 1 after two-button
    scripts/diagnostics_table.py out/diagnostics10 d40  # configs/diagnostics_seeds10.yaml

Beyond the sweep's own table.md: the per-seed counts side by side, the mean duration of a
training attempt (the demonstrations' time scale) and the test failures by reason. The Wilson
intervals are the sweep's (sweep.json).
"""
import collections
import csv
import json
import os
import sys

from sweep_runs import study_runs

ROWS = [
    ("baseline", "as configs/paper.yaml"),
    ("demo_done", "demonstrations go on to the teacher's done (demo_depth 0.6)"),
    ("shared", "shared control in training (take_back)"),
    ("direct", "teacher: direct approach, no pause"),
    ("neck65", "neck pitch down to −65° (Table I)"),
    ("sync", "weights copied to the prediction network every 1 s"),
    ("clamp", "codes clamped into their range"),
    ("slow", "slower demonstrations (speeds × 0.75)"),
    ("train80", "80 demonstrations (Fig. 11b's 40 more)"),
    ("rates", "the paper's rates: predicting at 40 Hz, learning at 13.3 Hz"),
    ("neutral", "teacher: target-neutral approach (lines up for its target behind the cube)"),
    ("steady", "teacher: half the variability (speeds, path, tremor)"),
    ("fixed_speeds", "teacher: the same speeds every attempt"),
    ("fixed_path", "teacher: no path spread"),
    ("no_tremor", "teacher: no tremor"),
    ("fixed_timing", "teacher: the same reaction and pause every attempt"),
    ("grip", "probe (not the paper's): robot-cube friction 1.0, the table's as before"),
    ("stop05", "probe (not the paper's): stop threshold 0.05 at test"),
    ("centroid", "probe (not the paper's): centroid decoder"),
    ("gaussian", "probe (not the paper's): gaussian decoder"),
]
SPHERE = ("baseline", "clamp", "neck65")  # the experiments run with the random sphere too


def wilson_intervals(root):
    """{(study, phase): (successes, attempts, Wilson 95 % interval)} from the sweep's sweep.json."""
    with open(os.path.join(root, "sweep.json")) as f:
        return {(c["study"], c["phase"]): (c["successes"], c["attempts"], c["wilson95"])
                for c in json.load(f)["conditions"]}


def attempts(study_dir):
    """Each complete run's attempts.csv rows, seed by seed."""
    for run in study_runs(study_dir):
        with open(run + "/attempts.csv") as f:
            yield list(csv.DictReader(f))


def reason(text):
    for key, label in (("stopped", "stop"), ("time", "time"), ("off", "off"), ("wrong", "wrong")):
        if key in text:
            return label
    return "other"  # e.g. a physics blow-up: not one of the task's own failures


def phase_counts(runs, phase):
    """Per-seed successes, the attempts and the failures by reason of one phase."""
    ks = [sum(a["success"] == "1" for a in rows if a["phase"] == phase) for rows in runs]
    n = sum(a["phase"] == phase for rows in runs for a in rows)
    fails = collections.Counter(reason(a["reason"]) for rows in runs for a in rows
                                if a["phase"] == phase and a["success"] == "0")
    return ks, n, fails


def failure_cell(fails):
    other = f" (+ {fails['other']} other)" if fails["other"] else ""
    return f"{fails['stop']} / {fails['time']} / {fails['off']} / {fails['wrong']}{other}"


def rate_cell(k, n, sweep, study, phase):
    """k/n with the sweep's Wilson interval (it must count the same runs as the script)."""
    if not n:
        return "not run"
    if sweep.get((study, phase), (None, None))[:2] != (k, n):
        sys.exit(f"{study}, {phase}: sweep.json does not count the {n} attempts of the runs "
                 "(no such condition, or written before they finished: hebbsim sweep --gather)")
    lo, hi = sweep[study, phase][2]
    return f"{k}/{n} = {100 * k / n:.1f} % ({100 * lo:.0f}–{100 * hi:.0f})"


def main(root, half):
    conds = {"d40": ("1", "2"), "d20": ("5", "6"), "hyp": ("3", "4"), "hyp20": ("7", "8")}[half]
    head = f"| experiment | condition {conds[0]} (4 s) | condition {conds[1]} (2 s) |"
    head += " random sphere |" if half == "d40" else ""
    head += (f" per seed (c{conds[0]}; c{conds[1]}) | train s/attempt |"
             f" test failures (c{conds[0]} + c{conds[1]}): stopped / time / off table / wrong target |")
    print(head)
    print("|---" * (head.count("|") - 1) + "|")
    sweep = wilson_intervals(root)
    for name, label in ROWS:
        runs = list(attempts(f"{root}/runs/{name}_{half}"))
        if half.startswith("hyp") and not runs:
            continue
        cells, per, fails = [], [], collections.Counter()
        train = [float(a["duration_s"]) for rows in runs for a in rows if a["phase"] == "train"]
        for phase in ("test", "test_2s"):
            ks, n, phase_fails = phase_counts(runs, phase)
            fails.update(phase_fails)
            cells.append(rate_cell(sum(ks), n, sweep, f"{name}_{half}", phase))
            per.append(" ".join(map(str, ks)))
        row = f"| {label} | {cells[0]} | {cells[1]} |"
        if half == "d40":
            sphere = [a for rows in attempts(f"{root}/runs/{name}_sphere") for a in rows
                      if a["phase"] == "test"]
            k = sum(a["success"] == "1" for a in sphere)
            row += (f" {k}/{len(sphere)} = {100 * k / len(sphere):.1f} % |" if sphere
                    else (" not run |" if name in SPHERE else " — |"))
        mean_train = f"{sum(train) / len(train):.1f}" if train else "—"
        row += f" {per[0]}; {per[1]} | {mean_train} | {failure_cell(fails)} |"
        print(row)


AFTER = [
    ("baseline_d40", "test", "condition 1 (as configs/paper.yaml)"),
    ("after_buttons_d40", "test_pushing", "after learning two-button (the paper's study)"),
    ("after_buttons_unlearned_d40", "test_pushing",
     "after the two-button demonstrations, not learned"),
]


def after(root):
    print("| condition 1 | success | per seed | failures: stopped / time / off table / wrong target |")
    print("|---|---|---|---|")
    sweep = wilson_intervals(root)
    for study, phase, label in AFTER:
        ks, n, fails = phase_counts(list(attempts(f"{root}/runs/{study}")), phase)
        print(f"| {label} | {rate_cell(sum(ks), n, sweep, study, phase)} | {' '.join(map(str, ks))} |"
              f" {failure_cell(fails)} |")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[2] == "after":
        sys.exit(after(sys.argv[1]))
    if len(sys.argv) != 3 or sys.argv[2] not in ("d40", "d20", "hyp", "hyp20"):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
