#!/usr/bin/env python3
"""The diagnostics table of shared control during training (docs/teaching.md): per study,
test success pooled over the seeds, how often the teacher took control back in training
(and why), and the network's learning time (s of kept teacher actuation).
    scripts/shared_control_table.py out/shared_control"""
import csv
import json
import pathlib
import sys

from sweep_runs import study_runs

out = pathlib.Path(sys.argv[1])
print("| study | test success | training attempts | teacher took back | (stopped / drifted) | learning time |")
print("|---|---|---|---|---|---|")
for study in sorted((out / "runs").iterdir()):
    k = n = train = took = stopped = drifted = 0
    learn = 0.0
    runs = [pathlib.Path(r) for r in study_runs(str(study))]
    for run in runs:
        for row in csv.DictReader(open(run / "attempts.csv")):
            if row["phase"] == "test":
                n += 1
                k += int(row["success"])
            elif row["phase"] == "train":
                train += 1
                if row.get("took_back") == "1":
                    took += 1
                    stopped += row.get("took_back_why") == "stopped"
                    drifted += row.get("took_back_why") == "drifted"
        learn += json.load(open(run / "weights_train.json"))["learn_time_s"]
    print(f"| {study.name} | {k}/{n} = {100 * k / max(n, 1):.1f} % | {train} | {took} "
          f"({100 * took / max(train, 1):.0f} %) | {stopped} / {drifted} | "
          f"{learn / max(len(runs), 1):.0f} s per run |")
