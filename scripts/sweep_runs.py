"""The run directories a script of scripts/ reads: `SCRIPT OUT [STUDY]`, where OUT is a
sweep's --out directory (its runs/STUDY/seed* in seed order) or one run's --out."""
import glob
import os
import re
import sys


def seed_of(run):
    """The seed of a run directory (…/seedN)."""
    return int(re.sub(r"\D", "", run.rsplit("seed", 1)[1]) or 0)


def by_seed(runs):
    """Run directories in seed order: seed10 after seed9, not after seed1."""
    return sorted(runs, key=seed_of)


def study_runs(study_dir):
    """A study's finished runs (summary.json written; not seedN.partial nor its log), in seed order."""
    runs = glob.glob(os.path.join(study_dir, "seed*"))
    return by_seed(r for r in runs if os.path.exists(os.path.join(r, "summary.json")))


def runs_of(root, study):
    if os.path.exists(os.path.join(root, "attempts.csv")):
        return [root]
    return study_runs(os.path.join(root, "runs", study))


def from_argv(usage, default_study="d40_nohyp"):
    """(study, runs) from sys.argv, or exit with the usage or what is missing."""
    if len(sys.argv) < 2:
        sys.exit(usage)
    root, study = sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else default_study
    runs = runs_of(root, study)
    if not runs:
        sys.exit(f"no runs of {study} under {root}")
    return study, runs
