#!/usr/bin/env python3
"""The paper's pattern, line by line, checked on a sweep of configs/paper.yaml.

    scripts/paper_pattern.py OUT [OUT ...]     (OUT: a sweep's --out directory)

Reads OUT/sweep.json (written by `hebbsim sweep` and `hebbsim report`) and prints a Markdown
table: each line of the pattern (issue 15), what the sweep measured, and whether it holds.
With several sweeps (other seed blocks), one column each.
"""
import json
import sys


def load(out):
    with open(out + "/sweep.json") as f:
        s = json.load(f)
    rates = {c["condition"]: c["successes"] / c["attempts"] for c in s["conditions"] if c["attempts"]}
    cmp = {(c["from"], c["to"]): c for c in s.get("comparisons", [])}
    pairs = {}
    for p in s.get("paired", []):
        pairs[(p["a"], p["b"])] = p
        pairs[(p["b"], p["a"])] = {"only_a": p["only_b"], "only_b": p["only_a"], "p": p["p"]}
    label = f"seeds {s['first_seed']}–{s['first_seed'] + s['seeds'] - 1}"
    return label, rates, cmp, pairs


def pct(x):
    return f"{100 * x:.1f} %"


def lines(rates, cmp, pairs):
    r = rates.get
    out = []

    def add(claim, measured, holds):
        out.append((claim, measured, "holds" if holds else "does not hold"))

    c1 = r("condition1", float("nan"))
    add("condition 1 ≥ 90 %", pct(c1), c1 >= 0.90)
    c2, c6, c8 = r("condition2"), r("condition6"), r("condition8")
    add("conditions 6 and 8 ≥ 15 points above condition 2",
        f"6: {100 * (c6 - c2):+.1f}, 8: {100 * (c8 - c2):+.1f} points", min(c6, c8) - c2 >= 0.15)
    rel = r("condition4") / c2 - 1 if c2 else float("nan")
    add("hypotheses raise condition 2 by ≥ 20 % (relative)", f"{100 * rel:+.1f} %", rel >= 0.20)
    for name in ("random_sphere", "vision_only"):
        p = pairs.get(("condition1", name))
        if p is None:
            add(f"{name.replace('_', ' ')} not significantly below condition 1", "not paired", False)
            continue
        below = r(name) < c1
        add(f"{name.replace('_', ' ')} not significantly below condition 1 (McNemar)",
            f"{pct(r(name))} vs {pct(c1)}, p = {p['p']:.3g}", not (below and p["p"] <= 0.05))
    add("two-button 100 % at 4 s", pct(r("two_button_4s")), r("two_button_4s") >= 1.0)
    add("two-button ≥ 97.5 % at 2 s", pct(r("two_button_2s")), r("two_button_2s") >= 0.975)
    c = cmp.get(("condition1", "after_two_button"))
    lo, hi = c["relative95"] if c else (None, None)
    within = lo is not None and hi is not None and lo <= -0.112 <= hi
    add("condition 1 after two-button about 11.2 % (relative) below condition 1 (in the 95 % interval)",
        f"{100 * c['relative']:+.1f} % ({100 * lo:+.1f} to {100 * hi:+.1f} %)" if c and lo is not None
        else "—", within)
    return out


def main(outs):
    sweeps = [load(o) for o in outs]
    rows = [lines(rates, cmp, pairs) for _, rates, cmp, pairs in sweeps]
    head = "| the paper's pattern | " + " | ".join(label for label, *_ in sweeps) + " |"
    print(head)
    print("|---|" + "---|" * len(sweeps))
    for i, (claim, _, _) in enumerate(rows[0]):
        cells = [f"{row[i][1]}: {row[i][2]}" for row in rows]
        print(f"| {claim} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
