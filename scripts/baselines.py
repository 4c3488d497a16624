#!/usr/bin/env python3
"""The predictive Hebbian pair against the plain Hebbian rule and behaviour cloning.

    hebbsim sweep configs/baselines.yaml --jobs 2 --out out/baselines
    PYTHONPATH=build/python python3 scripts/baselines.py out/baselines [--epochs 50]

For every seed of the sweep, behaviour cloning (hebbsim.bc: robomimic's BC as the
reference) is trained on exactly the samples the network learned from (the source runs'
demos.h5, filter key `learned`: the successful demonstrations, sample by sample while the
teacher acted), with the network's inputs (encoders and pixels at 0, 1.5 and 3 s), and
rolled out through hebbsim.Env from the same test attempts (start, target, the teacher's
first seconds, the takeover). Two-button: BC learns condition 1's and the buttons'
demonstrations together, as one data set (the network learned them one after the other).
Each seed's result is kept in OUT/bc/STUDY/seedN.json (a rerun goes on where it stopped);
then OUT/baselines.md (the table) and OUT/baselines.png, OUT/baselines_seeds.png. The paired
numbers are `hebbsim compare`'s: the network against the plain rule in the sweep itself, and
against BC, whose test attempts are written as a sweep of their own (OUT/bc/sweep.json,
OUT/bc/runs/STUDY/seedN/attempts.csv).
$HEBBSIM is the executable (default: the build tree's, else `hebbsim` on PATH).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_runs import seed_of, study_runs  # noqa: E402

import hebbsim  # noqa: E402

# Condition -> (network study, plain Hebbian study, phase, the network's condition in
# configs/baselines.yaml; the plain rule's is NAME_hebbian); BC's data and environment.
CONDITIONS = [
    ("condition 1 (d = 40 mm, 4 s)", "d40_nohyp", "d40_hebbian", "test", "condition1"),
    ("condition 2 (d = 40 mm, 2 s)", "d40_nohyp", "d40_hebbian", "test_2s", "condition2"),
    ("condition 5 (d = 20 mm, 4 s)", "d20_nohyp", "d20_hebbian", "test", "condition5"),
    ("condition 6 (d = 20 mm, 2 s)", "d20_nohyp", "d20_hebbian", "test_2s", "condition6"),
    ("two-button, 4 s", "two_button", "two_button_hebbian", "test_buttons_4s", "two_button_4s"),
    ("two-button, 2 s", "two_button", "two_button_hebbian", "test_buttons_2s", "two_button_2s"),
]
BUILT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "bin", "hebbsim")
HEBBSIM = os.environ.get("HEBBSIM") or (BUILT if os.path.exists(BUILT) else "hebbsim")
# Where BC's demonstrations come from, per study it is rolled out in.
DATA = {"d40_nohyp": ["d40_nohyp"], "d20_nohyp": ["d20_nohyp"],
        "two_button": ["d40_nohyp", "two_button"]}


def attempts(run, phase):
    with open(os.path.join(run, "attempts.csv")) as f:
        return [r for r in csv.DictReader(f) if r["phase"] == phase]


def outcomes(run, phase):
    return [r["success"] == "1" for r in attempts(run, phase)]


def start(row):
    """Where an attempt started and what it aimed at (the task's columns)."""
    return tuple(row.get(k) for k in ("start_x", "start_y", "target", "task"))


def learning_steps(run):
    """The network's learning steps that were kept (prediction_rmse.csv, committed)."""
    with open(os.path.join(run, "prediction_rmse.csv")) as f:
        return sum(int(r["learn_steps"]) for r in csv.DictReader(f) if r["learning"] == "committed")


def bc_seed(out, study, seed, epochs):
    """BC for one seed of `study`: trained, rolled out in each of its phases (cached)."""
    path = os.path.join(out, "bc", study, f"seed{seed}.json")
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    from hebbsim import bc

    run = os.path.join(out, "runs", study, f"seed{seed}")
    demos = [os.path.join(out, "runs", s, f"seed{seed}", "demos.h5") for s in DATA[study]]
    data = bc.samples(demos)
    policy, training = bc.train(data, seed=seed, epochs=epochs)
    result = {"training": training, "demos": data["demos"], "phases": {}}
    env = hebbsim.Env(os.path.join(run, "config.resolved.yaml"), delays=bc.DELAYS[1:],
                      inputs=bc.INPUTS)
    for phase in sorted({c[3] for c in CONDITIONS if c[1] == study}):
        n = next(p["attempts"] for p in env.phases if p["name"] == phase)
        env.phase = phase
        result["phases"][phase] = [{"success": bool(i["success"]), "reason": i["reason"],
                                    "duration_s": i["duration_s"],
                                    "start": start(i["annotations"])}
                                   for i in bc.rollout(env, policy, range(n))]
    env.close()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".partial", "w") as f:
        json.dump(result, f)
    os.replace(path + ".partial", path)
    return result


def write_bc_sweep(out, bc_results, seeds):
    """BC's test attempts as a sweep of their own (OUT/bc), for `hebbsim compare OUT OUT/bc`."""
    root, conditions = os.path.join(out, "bc"), []
    for _, study, _, phase, name in CONDITIONS:
        per_seed = []
        for s in seeds:
            run = os.path.join("runs", study, f"seed{s}")
            os.makedirs(os.path.join(root, run), exist_ok=True)
            path = os.path.join(root, run, "attempts.csv")
            with open(path + ".partial", "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["phase", "success", "start_x", "start_y", "target", "task"])
                for p, attempts in sorted(bc_results[study, s]["phases"].items()):
                    w.writerows([p, int(o["success"]), *o["start"]] for o in attempts)
            os.replace(path + ".partial", path)
            per_seed.append({"seed": s, "run": run})
        n = sum(len(bc_results[study, s]["phases"][phase]) for s in seeds)
        conditions.append({"condition": name, "study": study, "phase": phase, "attempts": n,
                           "per_seed": per_seed})
    with open(os.path.join(root, "sweep.json.partial"), "w") as f:
        json.dump({"sweep": "behaviour cloning", "conditions": conditions}, f, indent=2)
    os.replace(os.path.join(root, "sweep.json.partial"), os.path.join(root, "sweep.json"))


def compare(base, other, conditions):
    """{condition of base: `hebbsim compare --json`'s row} (conditions: NAME or NAME=OTHER)."""
    done = subprocess.run([HEBBSIM, "compare", base, other, "--json", *conditions],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"hebbsim compare: {done.stderr.strip()}")
    return {c["condition"]: c for c in json.loads(done.stdout)["conditions"]}


def difference(mean, interval):
    """A difference over seeds, in points, with its t 95 % interval when there is one."""
    if interval[0] is None:
        return f"{100 * mean:+.1f}"
    return f"{100 * mean:+.1f} ({100 * interval[0]:+.1f} to {100 * interval[1]:+.1f})"


def paired(only_a, only_b, p):
    return f"{only_a} / {only_b}, p = {p:.2g}"


def rate(per_seed):
    k, n = sum(map(sum, per_seed)), sum(map(len, per_seed))
    return f"{k}/{n} = {100 * k / n:.1f} %"


def figures(out, rows, seeds):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no figures: matplotlib is missing (apt-get install python3-matplotlib)")
        return
    methods = [("predictive Hebbian", "#1f77b4"), ("plain Hebbian", "#7f7f7f"),
               ("behaviour cloning", "#d62728")]
    fig, ax = plt.subplots(figsize=(10, 4.2))
    for m, (name, colour) in enumerate(methods):
        for c, row in enumerate(rows):
            per_seed = row[m + 1]
            rates = [100 * sum(s) / len(s) for s in per_seed]
            x = c + (m - 1) * 0.27
            total = 100 * sum(map(sum, per_seed)) / sum(map(len, per_seed))
            ax.bar(x, total, 0.25, color=colour, alpha=0.35, label=name if c == 0 else None)
            ax.scatter([x + (i / len(rates) - 0.5) * 0.18 for i in range(len(rates))], rates,
                       s=9, color=colour, zorder=3)
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels([r[0].replace(" (", "\n(") for r in rows], fontsize=8)
    ax.set_ylabel("test success (%): bars pooled, dots per seed")
    ax.set_ylim(0, 118)
    ax.legend(loc="upper center", ncol=3, fontsize=8)
    ax.set_title(f"The same demonstrations, three learners ({len(seeds)} seeds, "
                 f"{seeds[0]}-{seeds[-1]})")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "baselines.png"), dpi=110)
    # Per seed: BC against the network, each condition a panel.
    fig, axes = plt.subplots(1, len(rows), figsize=(12, 2.8), sharey=True)
    for ax, row in zip(axes, rows):
        net = [100 * sum(s) / len(s) for s in row[1]]
        bcr = [100 * sum(s) / len(s) for s in row[3]]
        ax.plot([0, 100], [0, 100], color="#bbbbbb", lw=0.8)
        ax.scatter(net, bcr, s=12, color="#d62728")
        ax.set_title(row[0].split(" (")[0], fontsize=8)
        ax.set_xlabel("network (%)", fontsize=8)
        ax.set_xlim(-5, 105), ax.set_ylim(-5, 105)
    axes[0].set_ylabel("BC (%)", fontsize=8)
    fig.suptitle("per seed: behaviour cloning against the predictive Hebbian pair", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "baselines_seeds.png"), dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the --out directory of configs/baselines.yaml's sweep")
    parser.add_argument("--epochs", type=int, default=50, help="BC epochs of 100 gradient steps")
    args = parser.parse_args()
    out = args.out
    seeds = [seed_of(r) for r in study_runs(os.path.join(out, "runs", "two_button_hebbian"))]
    if not seeds:
        sys.exit(f"no finished sweep under {out} (hebbsim sweep configs/baselines.yaml)")
    bc_results = {}
    for study in DATA:
        for seed in seeds:
            bc_results[study, seed] = bc_seed(out, study, seed, args.epochs)
            print(f"BC {study} seed {seed}: " + ", ".join(
                f"{p} {sum(o['success'] for o in r)}/{len(r)}"
                for p, r in bc_results[study, seed]["phases"].items()), flush=True)
    rows = []
    for label, study, hebbian, phase, _ in CONDITIONS:
        net = [outcomes(os.path.join(out, "runs", study, f"seed{s}"), phase) for s in seeds]
        heb = [outcomes(os.path.join(out, "runs", hebbian, f"seed{s}"), phase) for s in seeds]
        bcs = [[o["success"] for o in bc_results[study, s]["phases"][phase]] for s in seeds]
        # Paired only where every attempt started from the same place towards the same target.
        for s in seeds:
            a = [start(r) for r in attempts(os.path.join(out, "runs", study, f"seed{s}"), phase)]
            b = [start(r) for r in attempts(os.path.join(out, "runs", hebbian, f"seed{s}"), phase)]
            c = [tuple(o["start"]) for o in bc_results[study, s]["phases"][phase]]
            if not a == b == c:
                sys.exit(f"{label}, seed {s}: the learners' attempts did not start alike")
        rows.append((label, net, heb, bcs))
    write_bc_sweep(out, bc_results, seeds)
    names = [c[4] for c in CONDITIONS]
    vs_bc = compare(out, os.path.join(out, "bc"), names)
    vs_plain = compare(out, out, [f"{n}={n}_hebbian" for n in names])
    with open(os.path.join(out, "baselines.md"), "w") as f:
        f.write(f"Seeds {seeds[0]}-{seeds[-1]} ({len(seeds)}); each cell: successes over "
                "every test attempt of every seed. Paired: attempt i of a seed starts from the "
                "same place towards the same target for all three learners; only A / only B "
                "are the attempts one of the two won, with the exact McNemar p; the per-seed "
                "difference is the mean over seeds with Student's t 95 % interval (points).\n\n")
        f.write("| condition | predictive Hebbian | plain Hebbian | BC | BC - predictive, per seed "
                "| only predictive / only BC | plain - predictive, per seed "
                "| only predictive / only plain |\n|---|---|---|---|---|---|---|---|\n")
        for (label, net, heb, bcs), condition in zip(rows, (c[4] for c in CONDITIONS)):
            b, h = vs_bc[condition], vs_plain[condition]
            f.write(f"| {label} | {rate(net)} | {rate(heb)} | {rate(bcs)} "
                    f"| {difference(b['difference'], b['difference95'])} "
                    f"| {paired(b['only_base'], b['only_other'], b['mcnemar_p'])} "
                    f"| {difference(h['difference'], h['difference95'])} "
                    f"| {paired(h['only_base'], h['only_other'], h['mcnemar_p'])} |\n")
        # What each learner used: the same samples (checked), once online or many times offline.
        steps = [learning_steps(os.path.join(out, "runs", "d40_nohyp", f"seed{s}")) for s in seeds]
        train = [bc_results["d40_nohyp", s]["training"] for s in seeds]
        for s, n, t in zip(seeds, steps, train):
            if n != t["samples"]:
                sys.exit(f"seed {s}: the network learned from {n} samples, BC from {t['samples']}")
        f.write("\nTraining on condition 1's demonstrations (mean over seeds):\n\n"
                "| learner | samples learned from | how | passes over them | CPU time |\n"
                "|---|---|---|---|---|\n")
        f.write(f"| predictive Hebbian pair | {sum(steps) / len(steps):.0f} | online, each sample "
                "once as it happens, kept only if the attempt succeeds | 1 | see docs/baselines.md |\n")
        f.write(f"| behaviour cloning | {sum(t['samples'] for t in train) / len(train):.0f} | offline, "
                f"all demonstrations at once, random batches of 100 | "
                f"{sum(t['passes'] for t in train) / len(train):.0f} "
                f"({train[0]['gradient_steps']} gradient steps) | "
                f"{sum(t['cpu_s'] for t in train) / len(train):.1f} s |\n")
    print(open(os.path.join(out, "baselines.md")).read())
    figures(out, rows, seeds)


if __name__ == "__main__":
    main()
