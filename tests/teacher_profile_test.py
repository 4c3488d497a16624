#!/usr/bin/env python3
"""scripts/teacher_profile.py on a hand-made run whose figures are known."""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

script = os.path.join(sys.argv[1], "scripts", "teacher_profile.py")
JOINTS = ["shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_prosup", "wrist_pitch",
          "wrist_yaw", "neck_pitch", "neck_roll", "neck_yaw", "eyes_tilt", "eyes_pan"]
N = 10  # attempts per target


def make_run(root):
    """Targets a (farther: the gaze ends higher) and b. Per attempt i of a target, e = +-1:
    wrist_pitch is -50 + e for a, -46 + e for b (d' = 4 / sd(+-1) = 3.79 at every time);
    shoulder_roll is 10 + e for both (d' = 0); wrist_yaw = 100 * start_x (R^2 = 1 for both).
    Hand paths: a's run along x at y = i mm, b's along y at x = -0.30 + i mm: every pair
    crosses. The hand ends 0.01 * e m beside the cube in y (RMS 10 mm)."""
    os.makedirs(root)
    head = ["attempt", "phase", "t", "actor"] + JOINTS + ["hand_x", "hand_y", "hand_z",
            "task.cube_x", "task.cube_y", "task.cube_z", "task.target.a_x", "task.target.a_y",
            "task.target.a_z", "task.target.b_x", "task.target.b_y", "task.target.b_z"]
    attempts = [["attempt", "phase", "index", "success", "reason", "duration_s", "takeover_s",
                 "robot_from_s", "stopped_at_s", "task", "target", "d", "start_x", "start_y"]]
    rows = []
    for k in range(2 * N):
        target, i = ("a", k // 2) if k % 2 == 0 else ("b", k // 2)
        e = 1 if i % 2 == 0 else -1
        sx, sy = -0.33 + 0.002 * i, -0.20
        duration = 5.0 + 0.1 * i
        attempts.append([k, "train", k, 1, "cube in target " + target, duration, "", "", "",
                         "task", target, 0.04, sx, sy])
        for step in range(1, int(round(duration * 10)) + 1):
            t = step / 10
            j = dict.fromkeys(JOINTS, 0.0)
            j["wrist_pitch"] = (-50 if target == "a" else -46) + e
            j["shoulder_roll"] = 10 + e
            j["wrist_yaw"] = 100 * sx
            j["neck_pitch"] = -30 if target == "a" else -40
            u = t / duration
            if target == "a":
                hand = (-0.25 - 0.1 * u, -0.25 + 0.001 * i, 0.0)
            else:
                hand = (-0.30 + 0.001 * i, -0.20 - 0.1 * u, 0.0)
            cube = (hand[0], hand[1] - 0.01 * e, -0.03)
            rows.append([k, "train", t, "teacher"] + [j[n] for n in JOINTS] + list(hand) + list(cube)
                        + [-0.40, -0.22, -0.048, -0.36, -0.22, -0.048])
    for name, table in (("attempts.csv", attempts), ("trajectories.csv", [head] + rows)):
        with open(os.path.join(root, name), "w", newline="") as f:
            csv.writer(f).writerows(table)
    open(os.path.join(root, "summary.json"), "w").close()


def run(*args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def close(a, b, tol, what):
    if not math.isclose(a, b, abs_tol=tol):
        sys.exit(f"{what}: {a}, expected {b}")


with tempfile.TemporaryDirectory() as tmp:
    root = os.path.join(tmp, "run")
    make_run(root)
    out = os.path.join(tmp, "profile.json")
    done = run(root, "--json", out)
    if done.returncode != 0:
        sys.exit(f"profile failed: {done.stderr}")
    with open(out) as f:
        p = json.load(f)
    demo = p["demonstrations"]
    sep = demo["separability"]
    sd = math.sqrt(N / (N - 1))  # the sample sd of N values of +-1
    close(sep["wrist_pitch"]["at_2s"], 4 / sd, 1e-9, "wrist pitch d'")
    close(sep["wrist_pitch"]["frac2"], 1.0, 1e-9, "wrist pitch time with d' >= 2")
    close(sep["shoulder_roll"]["peak"], 0.0, 1e-9, "shoulder roll d'")
    if demo["top"] != "a":
        sys.exit(f"top target: {demo['top']}, expected a (the gaze ends higher on it)")
    close(demo["start_drive"]["a"]["wrist_yaw"]["r2"], 1.0, 1e-9, "wrist yaw R^2")
    close(demo["start_drive"]["a"]["wrist_yaw"]["explained_sd_deg"], 100 * 0.002 * sd * math.sqrt(
        sum((i - 4.5) ** 2 for i in range(N)) / N), 1e-9, "wrist yaw spread from the start")
    close(demo["crossing_fraction"], 1.0, 1e-9, "crossing fraction")
    close(demo["targets"]["a"]["final_hand_to_cube_rms_mm"], 10.0, 1e-9, "hand - cube RMS")
    close(p["teacher_success"][0] / p["teacher_success"][1], 1.0, 1e-9, "teacher success")
    # Thresholds: one that holds, one that does not -> exit 1, naming the failing row.
    table = os.path.join(tmp, "thresholds.csv")
    with open(table, "w") as f:
        f.write("id,figure,op,bound,statement\n"
                "X1,peak:wrist_pitch,>=,3,holds\n"
                "X2,peak:shoulder_roll,>=,1,does not hold\n")
    done = run(root, "--check", table)
    if done.returncode != 1 or "FAIL  X2" not in done.stdout or "pass  X1" not in done.stdout:
        sys.exit(f"--check: exit {done.returncode}\n{done.stdout[-600:]}")
print("teacher_profile: all figures as constructed")
