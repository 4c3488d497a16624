#!/usr/bin/env python3
"""Can the target be read from the arm before the robot takes over? The numbers of
docs/reproduction.md's "Why hypotheses add little here".

    scripts/target_at_takeover.py out/paper                 # d40_nohyp: conditions 1 and 2
    scripts/target_at_takeover.py out/paper d20_nohyp       # another study of a sweep
    scripts/target_at_takeover.py out/c1                    # one run

Per test phase (takeover_s set) and per run (one seed, one trained network): the joint
angles the network reads (Table I: six arm joints, neck pitch and yaw) at the takeover and
1.5 and 3 s before it (its delays; clipped at the attempt's start), standardised within
the run; each attempt's target is guessed by the nearest target centroid of the run's
other attempts (leave one out). A hypothesis label can only add what the arm does not
already say: where nearly every guess is right, the teacher's first seconds told the
target. Then success among the attempts guessed right and wrong.
"""
import csv
import os
import statistics

from sweep_runs import from_argv

JOINTS = ["shoulder_pitch", "shoulder_roll", "elbow", "wrist_prosup", "wrist_pitch",
          "wrist_yaw", "neck_pitch", "neck_yaw"]
DELAYS = [0.0, 1.5, 3.0]


def features(run, phases):
    """attempt number -> the joint angles at the takeover and at each delay before it."""
    wanted = {}  # attempt -> the times to sample
    for a, (phase, takeover) in phases.items():
        wanted[a] = [max(0.0, takeover - d) for d in DELAYS]
    samples = {}
    with open(os.path.join(run, "trajectories.csv")) as f:
        for r in csv.DictReader(f):
            a = int(r["attempt"])
            if a not in wanted:
                continue
            t = float(r["t"])
            row = [float(r[j]) for j in JOINTS]
            got = samples.setdefault(a, [None] * len(DELAYS))
            for k, when in enumerate(wanted[a]):
                if got[k] is None and t >= when - 1e-9:
                    got[k] = row
    return {a: sum(v, []) for a, v in samples.items() if None not in v}


def loo_nearest_centroid(x, y):
    cols = list(zip(*x))
    mu = [statistics.mean(c) for c in cols]
    sd = [statistics.pstdev(c) or 1.0 for c in cols]
    z = [[(v - m) / s for v, m, s in zip(row, mu, sd)] for row in x]
    right = []
    for i in range(len(y)):
        centroids = {}
        for label in set(y):
            rows = [z[k] for k in range(len(y)) if k != i and y[k] == label]
            if rows:
                centroids[label] = [statistics.mean(c) for c in zip(*rows)]
        guess = min(centroids, key=lambda l: sum((a - b) ** 2 for a, b in zip(z[i], centroids[l])))
        right.append(guess == y[i])
    return right


def main():
    study, runs = from_argv(__doc__)
    totals = {}
    for run in runs:
        by_phase = {}
        with open(os.path.join(run, "attempts.csv")) as f:
            for r in csv.DictReader(f):
                if r["takeover_s"] and r["target"]:
                    by_phase.setdefault(r["phase"], {})[int(r["attempt"])] = r
        for phase, attempts in sorted(by_phase.items()):
            x = features(run, {a: (phase, float(r["takeover_s"])) for a, r in attempts.items()})
            keys = sorted(x)
            right = loo_nearest_centroid([x[a] for a in keys], [attempts[a]["target"] for a in keys])
            t = totals.setdefault(phase, {"n": 0, "right": 0, "per_run": [],
                                          "ok_right": 0, "ok_wrong": 0})
            t["n"] += len(keys)
            t["right"] += sum(right)
            t["per_run"].append(f"{sum(right)}/{len(keys)}")
            for a, r_ok in zip(keys, right):
                success = attempts[a]["success"] == "1"
                t["ok_right" if r_ok else "ok_wrong"] += success
            t["takeover"] = attempts[keys[0]]["takeover_s"]
    print(f"{study} ({len(runs)} runs): the target read from the arm and neck angles "
          f"at takeover and {DELAYS[1]:g}, {DELAYS[2]:g} s before (leave-one-out nearest centroid)")
    for phase, t in totals.items():
        wrong = t["n"] - t["right"]
        print(f"  {phase} (takeover {t['takeover']} s): read right in {t['right']}/{t['n']} "
              f"= {100 * t['right'] / t['n']:.1f} % (per run {' '.join(t['per_run'])}); "
              f"success {t['ok_right']}/{t['right']} when read right, "
              f"{t['ok_wrong']}/{wrong} when not")


if __name__ == "__main__":
    main()
