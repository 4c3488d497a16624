#!/usr/bin/env python3
"""The profile of a teacher's demonstrations, measured from runs, beside the paper's own
description of its demonstrations (§IV.C.2, Figs. 6-8).

    scripts/teacher_profile.py RUN [RUN ...] [--study S] [--d20 RUN ...]
                               [--check THRESHOLDS.csv] [--json FILE] [--png FILE]

RUN: one run's --out directory, or a sweep's --out (then its runs of --study, default
d40_nohyp). --d20 gives runs of the same teacher at d = 20 mm, for the lines that compare
the two start squares. Two groups are profiled: the teacher's successful demonstrations
(attempts without a takeover) and the successful test attempts (the robot from the takeover).

Printed, per group: each joint's target separability d' over time (|mean_a - mean_b| over
the pooled standard deviation of the two targets' angles, attempts still running at t),
how much of each joint's spread the start position explains, per target, the fraction of
hand paths of the two targets that cross, the dispersion of final positions, durations and
speeds. --check evaluates a table of thresholds (docs/teacher_profile.md) on the
demonstrations and exits 1 when one fails. --png draws the separabilities over time
(needs matplotlib: Debian's python3-matplotlib).
"""
import argparse
import bisect
import csv
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_runs import runs_of  # noqa: E402

ARM = ["shoulder_pitch", "shoulder_roll", "elbow", "wrist_prosup", "wrist_pitch", "wrist_yaw"]
NECK = ["neck_pitch", "neck_yaw"]
JOINTS = ARM + NECK
STEP_S = 0.5          # the time grid of the separabilities
MIN_PER_TARGET = 5    # a separability needs this many attempts of each target still running
MOVED_M = 0.02        # a hand path starts where the hand has left its start by this much
TABLE_I_NECK_PITCH = (-65.0, -20.0)


class Attempt:
    def __init__(self, row):
        self.phase = row["phase"]
        self.success = row["success"] == "1"
        self.target = row["target"]
        self.start = (float(row["start_x"]), float(row["start_y"]))
        self.duration = float(row["duration_s"])
        self.takeover = row["takeover_s"] != ""
        self.t, self.joints, self.hand, self.cube = [], {j: [] for j in JOINTS}, [], []
        self.extra = {}

    def at(self, t):
        """The index of the last sample at or before t, or None once the attempt has ended."""
        if not self.t or t > self.t[-1] + 1e-9:
            return None
        return max(bisect.bisect_right(self.t, t + 1e-9) - 1, 0)


def read_run(run):
    with open(os.path.join(run, "attempts.csv")) as f:
        attempts = {int(r["attempt"]): Attempt(r) for r in csv.DictReader(f)}
    targets = {}
    with open(os.path.join(run, "trajectories.csv")) as f:
        reader = csv.reader(f)
        head = next(reader)
        col = {name: i for i, name in enumerate(head)}
        cube = next((n[:-2] for n in head if n.endswith(".cube_x")), None)
        for n in head:
            if ".target." in n and n.endswith("_x"):
                targets[n.rsplit(".target.", 1)[1][:-2]] = (col[n], col[n[:-2] + "_y"])
        first = next(reader, None)
        if first is not None:
            targets = {k: (float(first[x]), float(first[y])) for k, (x, y) in targets.items()}
            rows = [first] + list(reader)
        else:
            rows = []
        for r in rows:
            a = attempts.get(int(r[col["attempt"]]))
            if a is None:
                continue
            a.t.append(float(r[col["t"]]))
            for j in JOINTS:
                a.joints[j].append(float(r[col[j]]))
            a.hand.append((float(r[col["hand_x"]]), float(r[col["hand_y"]]), float(r[col["hand_z"]])))
            if cube:
                a.cube.append((float(r[col[cube + "_x"]]), float(r[col[cube + "_y"]])))
            for extra in ("eyes_tilt", "eyes_pan"):
                a.extra.setdefault(extra, []).append(float(r[col[extra]]))
    return list(attempts.values()), targets


def mean_sd(xs):
    m = statistics.fmean(xs)
    return m, statistics.stdev(xs) if len(xs) > 1 else 0.0


def dprime(a, b):
    if len(a) < MIN_PER_TARGET or len(b) < MIN_PER_TARGET:
        return float("nan")
    (ma, sa), (mb, sb) = mean_sd(a), mean_sd(b)
    pooled = math.sqrt((sa * sa + sb * sb) / 2)
    if pooled == 0:
        return 0.0 if ma == mb else float("inf")
    return abs(ma - mb) / pooled


def r_squared(ys, starts):
    """R^2 of y ~ 1 + start_x + start_y (least squares; one regressor when the other is constant)."""
    n = len(ys)
    if n < 6:
        return float("nan")
    my = statistics.fmean(ys)
    mx = [statistics.fmean(s[k] for s in starts) for k in (0, 1)]
    y = [v - my for v in ys]
    x = [[s[k] - mx[k] for k in (0, 1)] for s in starts]
    sxx = [[sum(r[i] * r[j] for r in x) for j in (0, 1)] for i in (0, 1)]
    sxy = [sum(r[i] * v for r, v in zip(x, y)) for i in (0, 1)]
    total = sum(v * v for v in y)
    if total == 0:
        return 0.0
    det = sxx[0][0] * sxx[1][1] - sxx[0][1] * sxx[1][0]
    scale = sxx[0][0] * sxx[1][1]
    if scale > 0 and abs(det) > 1e-9 * scale:
        b = [(sxx[1][1] * sxy[0] - sxx[0][1] * sxy[1]) / det,
             (sxx[0][0] * sxy[1] - sxx[1][0] * sxy[0]) / det]
        explained = b[0] * sxy[0] + b[1] * sxy[1]
    else:
        k = 0 if sxx[0][0] >= sxx[1][1] else 1
        explained = sxy[k] ** 2 / sxx[k][k] if sxx[k][k] > 0 else 0.0
    return min(1.0, max(0.0, explained / total))


def segments_cross(p, q, r, s):
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    d1, d2 = orient(r, s, p), orient(r, s, q)
    d3, d4 = orient(p, q, r), orient(p, q, s)
    return d1 * d2 <= 0 and d3 * d4 <= 0  # touching counts: the paths meet


def path_of(a):
    """The hand's horizontal path after it has left its start (the common start is no crossing)."""
    pts = [(h[0], h[1]) for h in a.hand]
    if not pts:
        return []
    x0, y0 = pts[0]
    k = next((i for i, (x, y) in enumerate(pts) if math.hypot(x - x0, y - y0) > MOVED_M), len(pts))
    return pts[k:]


def paths_cross(p, q):
    if len(p) < 2 or len(q) < 2:
        return False
    segs_q = [(q[i], q[i + 1], min(q[i][0], q[i + 1][0]), max(q[i][0], q[i + 1][0]),
               min(q[i][1], q[i + 1][1]), max(q[i][1], q[i + 1][1])) for i in range(len(q) - 1)]
    for i in range(len(p) - 1):
        a, b = p[i], p[i + 1]
        lx, hx = min(a[0], b[0]), max(a[0], b[0])
        ly, hy = min(a[1], b[1]), max(a[1], b[1])
        for c, d, qlx, qhx, qly, qhy in segs_q:
            if qlx <= hx and lx <= qhx and qly <= hy and ly <= qhy and segments_cross(a, b, c, d):
                return True
    return False


def rms_radius(points):
    if len(points) < 2:
        return float("nan")
    mx = statistics.fmean(p[0] for p in points)
    my = statistics.fmean(p[1] for p in points)
    return math.sqrt(statistics.fmean((p[0] - mx) ** 2 + (p[1] - my) ** 2 for p in points))


def cv(xs):
    if len(xs) < 2:
        return float("nan")
    m, s = mean_sd(xs)
    return s / m if m else float("nan")


def speeds(a):
    """Peak and mean (while moving) hand speed of an attempt, m/s."""
    v = []
    for i in range(1, len(a.t)):
        dt = a.t[i] - a.t[i - 1]
        if dt > 0:
            v.append(math.dist(a.hand[i], a.hand[i - 1]) / dt)
    moving = [x for x in v if x > 0.005]
    return (max(v) if v else float("nan"), statistics.fmean(moving) if moving else float("nan"))


def profile(attempts, targets):
    """Every figure of the profile of one group of attempts (all successful)."""
    names = sorted({a.target for a in attempts})
    out = {"attempts": len(attempts), "targets": {}}
    if len(names) != 2:
        out["error"] = f"needs attempts of two targets, has {names}"
        return out
    # Which target is the paper's "top": the one the gaze ends higher on (the farther one).
    elevation = {n: statistics.fmean(a.joints["neck_pitch"][-1] + a.extra["eyes_tilt"][-1]
                                     for a in attempts if a.target == n) for n in names}
    azimuth = {n: statistics.fmean(a.joints["neck_yaw"][-1] + a.extra["eyes_pan"][-1]
                                   for a in attempts if a.target == n) for n in names}
    top = max(names, key=lambda n: elevation[n])
    bottom = next(n for n in names if n != top)
    out["top"], out["bottom"] = top, bottom
    out["gaze_final_elevation_deg"] = elevation
    out["gaze_final_azimuth_deg"] = azimuth
    by = {n: [a for a in attempts if a.target == n] for n in names}
    durations = [a.duration for a in attempts]
    t_med = statistics.median(durations)
    out["median_duration_s"] = t_med
    grid = [STEP_S * k for k in range(1, int(max(durations) / STEP_S) + 1)]
    out["t"] = grid
    sep = {}
    for j in JOINTS:
        series = []
        for t in grid:
            vals = {n: [a.joints[j][i] for a in by[n] if (i := a.at(t)) is not None] for n in names}
            series.append(dprime(vals[names[0]], vals[names[1]]))
        sep[j] = series
    out["dprime"] = sep

    def at_time(j, t):
        k = round(t / STEP_S) - 1
        return sep[j][k] if 0 <= k < len(grid) else float("nan")

    def finite(xs):
        return [x for x in xs if not math.isnan(x)]

    summary = {}
    for j in JOINTS:
        window = [d for t, d in zip(grid, sep[j]) if t <= t_med + 1e-9]
        main = finite([d for t, d in zip(grid, sep[j]) if 1 - 1e-9 <= t <= t_med + 1e-9])
        summary[j] = {
            "at_1s": at_time(j, 1), "at_2s": at_time(j, 2), "at_4s": at_time(j, 4),
            "peak": max(finite(window), default=float("nan")),
            # over the attempt: from 1 s (when the hand has left its common start) to its median end
            "mean": statistics.fmean(main) if main else float("nan"),
            "frac2": sum(d >= 2 for d in main) / len(main) if main else float("nan"),
        }
    out["separability"] = summary
    # How much of each joint's spread, per target, the start position explains (deg).
    drive = {}
    for n in names:
        drive[n] = {}
        for j in JOINTS:
            best = (float("nan"), float("nan"), float("nan"))
            for t in grid:
                if t < 1 or t > t_med + 1e-9:
                    continue
                rows = [(a.joints[j][i], a.start) for a in by[n] if (i := a.at(t)) is not None]
                if len(rows) < 6:
                    continue
                ys = [y for y, _ in rows]
                r2 = r_squared(ys, [s for _, s in rows])
                explained = statistics.stdev(ys) * math.sqrt(r2) if not math.isnan(r2) else float("nan")
                if math.isnan(best[0]) or explained > best[0]:
                    best = (explained, r2, t)
            drive[n][j] = {"explained_sd_deg": best[0], "r2": best[1], "t": best[2]}
    out["start_drive"] = drive
    paths = {n: [path_of(a) for a in by[n]] for n in names}
    pairs = [(p, q) for p in paths[names[0]] for q in paths[names[1]]]
    out["crossing_fraction"] = sum(paths_cross(p, q) for p, q in pairs) / len(pairs) if pairs else float("nan")
    for n in names:
        finals = [a.hand[-1][:2] for a in by[n] if a.hand]
        offsets = [(a.hand[-1][0] - a.cube[-1][0], a.hand[-1][1] - a.cube[-1][1]) for a in by[n] if a.cube]
        peak, mean = zip(*(speeds(a) for a in by[n])) if by[n] else ((), ())
        d = [a.duration for a in by[n]]
        out["targets"][n] = {
            "attempts": len(by[n]),
            "centre": targets.get(n),
            "final_hand_rms_mm": 1000 * rms_radius(finals),
            "final_hand_to_cube_rms_mm": 1000 * rms_radius(offsets),
            "duration_mean_s": statistics.fmean(d), "duration_cv": cv(d),
            "peak_speed_mean_mm_s": 1000 * statistics.fmean(peak), "peak_speed_cv": cv(list(peak)),
            "moving_speed_mean_mm_s": 1000 * statistics.fmean(finite(list(mean)) or [float("nan")]),
        }
    return out


def neck_figures(attempts):
    """Neck pitch over the demonstrations: its range, and how much of the time it sits at its
    lowest value (pinned at a limit), counted from 1 s on."""
    vals = [v for a in attempts for t, v in zip(a.t, a.joints["neck_pitch"]) if t >= 1]
    if not vals:
        return {}
    lowest = min(vals)
    lo, hi = TABLE_I_NECK_PITCH
    return {"min_deg": lowest, "max_deg": max(vals),
            "pinned_fraction": sum(v <= lowest + 0.5 for v in vals) / len(vals),
            "inside_table_i_fraction": sum(lo <= v <= hi for v in vals) / len(vals)}


def load(paths, study):
    demos, tests, teacher = [], [], [0, 0]
    starts, targets = [], {}
    for root in paths:
        runs = runs_of(root, study)
        if not runs:
            sys.exit(f"teacher_profile: no runs of {study} under {root}")
        for run in runs:
            attempts, targets = read_run(run)
            for a in attempts:
                starts.append(a.start)
                if not a.takeover:
                    teacher[0] += a.success
                    teacher[1] += 1
                    if a.success:
                        demos.append(a)
                elif a.success:
                    tests.append(a)
    return demos, tests, teacher, starts, targets


def measure(paths, study, d20_paths):
    demos, tests, teacher, starts, targets = load(paths, study)
    result = {"runs": paths, "teacher_success": teacher,
              "demonstrations": profile(demos, targets), "tests": profile(tests, targets),
              "neck": neck_figures(demos)}
    result["layout"] = {
        "targets": targets,
        "start_x_range": [min(s[0] for s in starts), max(s[0] for s in starts)] if starts else None,
    }
    if d20_paths:
        d20, _, _, _, _ = load(d20_paths, study)
        result["demonstrations_d20"] = profile(d20, targets)
    return result


# ---- thresholds ----

def figure(result, name):
    """The value a threshold row names (docs/teacher_profile.md explains each)."""
    demo = result["demonstrations"]
    sep = demo.get("separability", {})
    if ":" in name and name.split(":")[0] in ("peak", "mean", "frac2", "at_2s", "at_4s"):
        key, joint = name.split(":")
        return sep[joint][key]
    if name == "shoulder_roll_rank_peak":  # 1 = the least separating of the joints the paper names
        named = ["shoulder_pitch", "shoulder_roll", "elbow", "wrist_pitch"]
        return 1 + sum(sep[j]["peak"] < sep["shoulder_roll"]["peak"] for j in named)
    if name == "wrist_pitch_rank_mean":  # 1 = the most separating arm joint over the attempt
        return 1 + sum(sep[j]["mean"] > sep["wrist_pitch"]["mean"] for j in ARM)
    if name == "neck_yaw_over_pitch_mean":
        return sep["neck_yaw"]["mean"] / sep["neck_pitch"]["mean"]
    if name.startswith("top_drive:") or name.startswith("top_drive_r2:"):
        key = "explained_sd_deg" if name.startswith("top_drive:") else "r2"
        return demo["start_drive"][demo["top"]][name.split(":")[1]][key]
    if name == "crossing_fraction":
        return demo["crossing_fraction"]
    if name in ("final_hand_to_cube_rms_mm", "duration_cv_min", "peak_speed_cv_min"):
        return min(t[name.removesuffix("_min")] for t in demo["targets"].values())
    if name in ("duration_cv_max", "peak_speed_cv_max"):
        return max(t[name.removesuffix("_max")] for t in demo["targets"].values())
    if name == "teacher_success":
        k, n = result["teacher_success"]
        return k / n if n else float("nan")
    if name.startswith("neck:"):
        return result["neck"][name.split(":")[1]]
    if name == "targets_beyond_starts_m":  # >= 0: every target centre farther than every start
        xs = [c[0] for c in result["layout"]["targets"].values()]
        return result["layout"]["start_x_range"][0] - max(xs)
    if name == "gaze_elevation_minus_azimuth_deg":
        el, az = demo["gaze_final_elevation_deg"], demo["gaze_final_azimuth_deg"]
        a, b = list(el)
        return abs(el[a] - el[b]) - abs(az[a] - az[b])
    if name == "top_is_named_top":
        return 1.0 if demo["top"] == "top" else 0.0

    def best(key, group):
        s = result.get(group, {}).get("separability", {})
        return max((s[j][key] for j in JOINTS if j in s and not math.isnan(s[j][key])),
                   default=float("nan"))

    if name == "best_at_2s":
        return best("at_2s", "demonstrations")
    if name == "best_at_4s":
        return best("at_4s", "demonstrations")
    if name == "best_at_2s_d20_minus_d40":
        return best("at_2s", "demonstrations_d20") - best("at_2s", "demonstrations")
    raise KeyError(f"unknown figure '{name}'")


def check(result, table):
    with open(table) as f:
        rows = [r for r in csv.DictReader(f) if not r["id"].startswith("#")]
    failed = 0
    lines = []
    for r in rows:
        try:
            value = figure(result, r["figure"])
        except (KeyError, IndexError, ValueError) as e:
            value, why = float("nan"), str(e)
        else:
            why = ""
        bound = float(r["bound"])
        ok = not math.isnan(value) and (value >= bound if r["op"] == ">=" else value <= bound)
        failed += not ok
        lines.append(f"{'pass' if ok else 'FAIL'}  {r['id']:<4} {r['figure']:<34} "
                     f"{value:9.3f} {r['op']} {bound:<7g} {r['statement']}{'  (' + why + ')' if why else ''}")
    return failed, lines


# ---- printing and drawing ----

def fmt(x, spec=".2f"):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def print_profile(title, p):
    print(f"\n## {title}: {p['attempts']} successful attempts")
    if "error" in p:
        print(p["error"])
        return
    print(f"top target: {p['top']} (the gaze ends higher on it), bottom: {p['bottom']}; "
          f"median duration {p['median_duration_s']:.1f} s")
    print("\n| joint | d' at 1 s | at 2 s | at 4 s | peak | mean over the attempt | time with d' >= 2 |")
    print("|---|---|---|---|---|---|---|")
    for j, s in p["separability"].items():
        print(f"| {j} | {fmt(s['at_1s'])} | {fmt(s['at_2s'])} | {fmt(s['at_4s'])} | "
              f"{fmt(s['peak'])} | {fmt(s['mean'])} | {fmt(100 * s['frac2'], '.0f')} % |")
    print("\nstart position -> joint (spread explained by start_x, start_y: deg, R^2):")
    print("\n| joint | " + " | ".join(p["start_drive"]) + " |")
    print("|---|" + "---|" * len(p["start_drive"]))
    for j in JOINTS:
        cells = [f"{fmt(d[j]['explained_sd_deg'], '.1f')} ({fmt(d[j]['r2'])})" for d in p["start_drive"].values()]
        print(f"| {j} | " + " | ".join(cells) + " |")
    print(f"\nhand paths of the two targets that cross: {fmt(100 * p['crossing_fraction'], '.0f')} % of pairs")
    print("\n| target | n | final hand RMS (mm) | hand - cube at the end, RMS (mm) | duration (s) | CV | peak speed (mm/s) | CV | moving speed (mm/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, t in p["targets"].items():
        print(f"| {n} | {t['attempts']} | {fmt(t['final_hand_rms_mm'], '.1f')} | "
              f"{fmt(t['final_hand_to_cube_rms_mm'], '.1f')} | {fmt(t['duration_mean_s'], '.1f')} | "
              f"{fmt(t['duration_cv'])} | {fmt(t['peak_speed_mean_mm_s'], '.0f')} | {fmt(t['peak_speed_cv'])} | "
              f"{fmt(t['moving_speed_mean_mm_s'], '.0f')} |")


def draw(result, png):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("teacher_profile: --png needs matplotlib (Debian: python3-matplotlib, "
                 "run with /usr/bin/python3)")
    groups = [("demonstrations", "the teacher's demonstrations"), ("tests", "successful test attempts")]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6), sharey=True)
    for ax, (key, title) in zip(axes, groups):
        p = result[key]
        if "error" in p:
            ax.set_title(f"{title}: {p['error']}")
            continue
        for j in JOINTS:
            style = "--" if j in NECK else "-"
            ax.plot(p["t"], [min(d, 8) for d in p["dprime"][j]], style, label=j.replace("_", " "))
        ax.axvline(2, color="grey", lw=0.8)
        ax.axvline(4, color="grey", lw=0.8)
        ax.axvline(p["median_duration_s"], color="black", lw=0.8, ls=":")
        ax.set_title(f"{title} ({p['attempts']}), top = {p['top']}", fontsize=10)
        ax.set_xlabel("time in the attempt (s); grey: the 2 and 4 s takeovers; dotted: median end")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("separability of the two targets, d'")
    # The legend on a panel that has lines (runs without tests leave the second one empty).
    drawn = [ax for ax in axes if ax.get_lines()]
    if drawn:
        drawn[-1].legend(fontsize=8, loc="upper left")
    fig.suptitle("Which joints tell the two targets apart, and when", fontsize=11)
    fig.tight_layout()
    tmp = png + ".partial.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--study", default="d40_nohyp")
    ap.add_argument("--d20", nargs="*", default=[])
    ap.add_argument("--check")
    ap.add_argument("--json")
    ap.add_argument("--png")
    args = ap.parse_args()
    result = measure(args.runs, args.study, args.d20)
    k, n = result["teacher_success"]
    print(f"# Teacher profile: {', '.join(args.runs)}")
    print(f"\nteacher alone: {k}/{n} demonstrations succeeded ({fmt(100 * k / n if n else float('nan'), '.1f')} %)")
    neck = result["neck"]
    if neck:
        print(f"neck pitch in the demonstrations: {neck['min_deg']:.1f} to {neck['max_deg']:.1f} deg "
              f"(Table I: -65 to -20); {100 * neck['pinned_fraction']:.0f} % of the time at its lowest "
              f"value; {100 * neck['inside_table_i_fraction']:.0f} % inside Table I's range")
    print_profile("The teacher's demonstrations", result["demonstrations"])
    if "demonstrations_d20" in result:
        print_profile("The teacher's demonstrations at d = 20 mm", result["demonstrations_d20"])
    print_profile("Successful test attempts", result["tests"])
    if args.json:
        with open(args.json + ".partial", "w") as f:
            json.dump(result, f, indent=1, default=str)
        os.replace(args.json + ".partial", args.json)
    if args.png:
        draw(result, args.png)
    if args.check:
        failed, lines = check(result, args.check)
        print(f"\n## Thresholds ({args.check}): {len(lines) - failed} of {len(lines)} hold")
        print("\n".join(lines))
        sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
