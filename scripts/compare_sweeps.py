#!/usr/bin/env python3
"""A diagnostic sweep against its baseline, condition by condition.

    scripts/compare_sweeps.py BASE OTHER [CONDITION ...]   (each a sweep's --out directory)

Both sweeps must have run the same seeds (e.g. configs/paper_seeds1.yaml against
configs/diagnostics_repeatable.yaml). Every condition both have (or those named) gets a row:
both rates, the difference over seeds (mean and Student's t 95 % interval, the seed being
the unit of replication) and, since attempt i of a seed starts from the same place towards
the same target in both (per-attempt random streams), the exact McNemar test over the pairs.
"""
import csv
import json
import math
import os
import sys

from sweep_runs import seed_of, study_runs


def load(out):
    with open(os.path.join(out, "sweep.json")) as f:
        s = json.load(f)
    return {c["condition"]: c for c in s["conditions"] if c["attempts"]}


def outcomes(out, cond):
    """{seed: [success of each attempt of the condition's phase, in order]}."""
    result = {}
    for run in study_runs(os.path.join(out, "runs", cond["study"])):
        with open(os.path.join(run, "attempts.csv")) as f:
            rows = [r for r in csv.DictReader(f) if r["phase"] == cond["phase"]]
        result[seed_of(run)] = [r["success"] == "1" for r in rows]
    return result


def mcnemar(only_a, only_b):
    """Two-sided exact McNemar p (binomial, p = 1/2, on the discordant pairs)."""
    n, k = only_a + only_b, min(only_a, only_b)
    if n == 0:
        return 1.0
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2**n)


def t_quantile(df, p=0.975):
    """Student's t quantile by bisection on the CDF (Simpson's rule on the density)."""
    c = math.gamma((df + 1) / 2) / (math.sqrt(df * math.pi) * math.gamma(df / 2))

    def cdf(x, steps=2000):
        h = x / steps
        f = [c * (1 + (i * h) ** 2 / df) ** (-(df + 1) / 2) for i in range(steps + 1)]
        return 0.5 + h / 3 * (f[0] + f[-1] + 4 * sum(f[1:-1:2]) + 2 * sum(f[2:-1:2]))

    lo, hi = 0.0, 50.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf(mid) < p else (lo, mid)
    return (lo + hi) / 2


def main(base, other, names):
    a, b = load(base), load(other)
    names = names or [c for c in a if c in b]
    na, nb = (os.path.basename(os.path.normpath(d)) for d in (base, other))
    print(f"| condition | {na} | {nb} | difference over seeds (t 95 %) "
          f"| paired: only {na} / only {nb}, exact McNemar p |")
    print("|---|---|---|---|---|")
    for name in names:
        if name not in a or name not in b:
            sys.exit(f"condition {name} is not in both sweeps")
        oa, ob = outcomes(base, a[name]), outcomes(other, b[name])
        seeds = sorted(oa)
        if not seeds or set(oa) != set(ob) or any(len(oa[s]) != len(ob[s]) for s in seeds):
            sys.exit(f"{name}: the two sweeps did not run the same seeds and attempts")
        ka, kb = (sum(sum(o[s]) for s in seeds) for o in (oa, ob))
        n = sum(len(oa[s]) for s in seeds)
        diffs = [(sum(ob[s]) - sum(oa[s])) / len(oa[s]) for s in seeds]
        mean = sum(diffs) / len(diffs)
        interval = ""
        if len(diffs) > 1:
            sd = math.sqrt(sum((d - mean) ** 2 for d in diffs) / (len(diffs) - 1))
            half = t_quantile(len(diffs) - 1) * sd / math.sqrt(len(diffs))
            interval = f" ({100 * (mean - half):+.1f} to {100 * (mean + half):+.1f})"
        only_a = sum(x and not y for s in seeds for x, y in zip(oa[s], ob[s]))
        only_b = sum(y and not x for s in seeds for x, y in zip(oa[s], ob[s]))
        print(f"| {name} | {ka}/{n} = {100 * ka / n:.1f} % | {kb}/{n} = {100 * kb / n:.1f} % "
              f"| {100 * mean:+.1f}{interval} | {only_a} / {only_b}, p = {mcnemar(only_a, only_b):.2g} |")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
