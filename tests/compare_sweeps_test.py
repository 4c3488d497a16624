#!/usr/bin/env python3
"""scripts/compare_sweeps.py on two hand-made sweeps whose counts are known."""
import json
import os
import subprocess
import sys
import tempfile

script = os.path.join(sys.argv[1], "scripts", "compare_sweeps.py")


def sweep(root, outcomes):
    """outcomes: {seed: [0/1 per test attempt]}; a train row, and an unfinished .partial run
    (no summary.json) beside them."""
    conditions = [{"condition": "condition1", "study": "d40", "phase": "test", "attempts": 1}]
    os.makedirs(root)
    with open(os.path.join(root, "sweep.json"), "w") as f:
        json.dump({"conditions": conditions}, f)
    for seed, results in list(outcomes.items()) + [("3.partial", [0])]:
        run = os.path.join(root, "runs", "d40", f"seed{seed}")
        os.makedirs(run)
        with open(os.path.join(run, "attempts.csv"), "w") as f:
            f.write("attempt,phase,success\n0,train,0\n")
            f.writelines(f"{i + 1},test,{s}\n" for i, s in enumerate(results))
        if "partial" not in str(seed):
            open(os.path.join(run, "summary.json"), "w").close()


def compare(a, b):
    return subprocess.run([sys.executable, script, a, b], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    base, other, short = (os.path.join(tmp, n) for n in ("base", "other", "short"))
    sweep(base, {1: [1, 1, 0, 0], 2: [1, 0, 1, 0]})
    sweep(other, {1: [1, 1, 1, 0], 2: [1, 1, 1, 1]})
    sweep(short, {1: [1, 1, 1, 0]})
    done = compare(base, other)
    row = done.stdout.splitlines()[-1]
    # 4/8 against 7/8; per seed +25 and +50 points (mean +37.5, t with 1 df: +/- 158.8);
    # discordant pairs 0 and 3: p = 2 / 2^3.
    expected = ("| condition1 | 4/8 = 50.0 % | 7/8 = 87.5 % | +37.5 (-121.3 to +196.3) "
                "| 0 / 3, p = 0.25 |")
    if done.returncode != 0 or row != expected:
        sys.exit(f"got\n{done.stdout}{done.stderr}\nexpected\n{expected}")
    # Swapped, the difference and the discordant pairs change sign and side.
    row = compare(other, base).stdout.splitlines()[-1]
    if "-37.5 (-196.3 to +121.3) | 3 / 0, p = 0.25" not in row:
        sys.exit(f"swapped: {row}")
    # Different seeds or attempts: refused, with the condition named.
    done = compare(base, short)
    if done.returncode == 0 or "condition1" not in done.stderr:
        sys.exit(f"mismatched sweeps accepted: {done.stdout}{done.stderr}")
print("compare_sweeps: ok")
