"""The run directories a script of scripts/ reads: `SCRIPT OUT [STUDY]`, where OUT is a
sweep's --out directory (its runs/STUDY/seed* in seed order) or one run's --out."""
import glob
import os
import re
import sys


def by_seed(runs):
    """Run directories (…/seedN) in seed order: seed10 after seed9, not after seed1."""
    return sorted(runs, key=lambda r: int(re.sub(r"\D", "", r.rsplit("seed", 1)[1]) or 0))


def runs_of(root, study):
    if os.path.exists(os.path.join(root, "attempts.csv")):
        return [root]
    return by_seed(glob.glob(os.path.join(root, "runs", study, "seed*")))


def from_argv(usage, default_study="d40_nohyp"):
    """(study, runs) from sys.argv, or exit with the usage or what is missing."""
    if len(sys.argv) < 2:
        sys.exit(usage)
    root, study = sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else default_study
    runs = runs_of(root, study)
    if not runs:
        sys.exit(f"no runs of {study} under {root}")
    return study, runs
