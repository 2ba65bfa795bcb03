#!/usr/bin/env python3
"""Compare the final configurations of two Umbra runs (summary.json files).

  compare_runs.py SCENARIO.yaml RUN_A RUN_B [--tolerance-diameters 1e-3]

Prints one JSON object: the region's diameter, the worst distance between the
final positions of the same robot id ("labelled") and after matching robots to
each other ("matched": a relabelling of the same optimum counts as agreement),
and whether the matched worst is within tolerance x diameter. Exit 0 when it
is, 1 when not, 2 on bad input (missing file, robots missing from a run).
"""
import argparse
import itertools
import json
import math
import sys

import yaml


def fail(message):
    print(f"compare_runs: {message}", file=sys.stderr)
    sys.exit(2)


def finals(run_dir):
    try:
        with open(f"{run_dir}/summary.json") as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read {run_dir}/summary.json: {e}")
    rows = summary.get("agents") or summary.get("robots") or []
    out = {r["id"]: tuple(r["final"]) for r in rows if r.get("final")}
    if not out:
        fail(f"{run_dir}/summary.json lists no final positions")
    return out, summary


def matched_worst(a, b):
    """Greedy matching on globally sorted pair distances; exact when the two
    configurations are close (every robot's nearest partner is unambiguous)."""
    pairs = sorted((math.dist(p, q), i, j) for (i, p), (j, q) in itertools.product(a.items(), b.items()))
    used_a, used_b, worst = set(), set(), 0.0
    for d, i, j in pairs:
        if i in used_a or j in used_b:
            continue
        used_a.add(i)
        used_b.add(j)
        worst = max(worst, d)
    return worst


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scenario")
    parser.add_argument("run_a")
    parser.add_argument("run_b")
    parser.add_argument("--tolerance-diameters", type=float, default=1e-3)
    args = parser.parse_args()
    try:
        with open(args.scenario) as f:
            region = yaml.safe_load(f)["region"]
    except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
        fail(f"cannot read the region of {args.scenario}: {e}")
    diameter = max(math.dist(p, q) for p, q in itertools.combinations(region, 2))
    a, summary_a = finals(args.run_a)
    b, summary_b = finals(args.run_b)
    if set(a) != set(b):
        fail(f"the runs have different robots: {sorted(set(a) ^ set(b))}")
    labelled = max(math.dist(a[i], b[i]) for i in a)
    matched = matched_worst(a, b)
    bound = args.tolerance_diameters * diameter
    result = {
        "robots": len(a),
        "diameter_m": diameter,
        "labelled_worst_m": labelled,
        "matched_worst_m": matched,
        "bound_m": bound,
        "within": matched <= bound,
        "H_final": [summary_a.get("H_final"), summary_b.get("H_final")],
        "converged": [summary_a.get("converged"), summary_b.get("converged")],
    }
    print(json.dumps(result))
    sys.exit(0 if result["within"] else 1)


main()
