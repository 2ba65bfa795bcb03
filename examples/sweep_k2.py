#!/usr/bin/env python3
"""Sweeps k2 on the paper's Fig. 3(a) mission and plots the final H and each
robot's distance to its nearest observer: the paper's (a) -> (b) story
(Sec. VI), where a larger k2 keeps the robots beside an observer farther
from it while the others end where they did.

    PYTHONPATH=build/python python3 examples/sweep_k2.py --out sweep_k2.png

Headless without a display (matplotlib's Agg backend). Needs numpy and matplotlib.
"""
import argparse
import csv
import os
import pathlib
import sys

import numpy as np

import umbra

HERE = pathlib.Path(__file__).resolve().parent


def nearest_observer_distances(scenario, positions):
    """(n,) m: each robot's distance to the nearest φ2 mean."""
    means = np.array([c["mean"] for c in scenario.avoid])
    return np.linalg.norm(positions[:, None, :] - means[None, :, :], axis=2).min(axis=1)


def sweep(scenario, k2_values):
    rows = []
    for k2 in k2_values:
        run = umbra.simulate(scenario.replace(k2=k2))
        rows.append({"k2": k2, "H": run.H[-1], "converged": run.summary["converged"],
                     "distances": nearest_observer_distances(scenario, run.final_positions)})
        print(f"k2 {k2:6.3f}: {run.summary['outcome']} after {run.summary['steps']} steps, H {run.H[-1]:.6g}",
              file=sys.stderr)
    return rows


def write_csv(path, scenario, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["k2", "H", "converged"] + [f"distance_{i}" for i in scenario.ids])
        for r in rows:
            writer.writerow([repr(r["k2"]), repr(r["H"]), r["converged"]] + [repr(d) for d in r["distances"]])


def plot(path, scenario, rows):
    import matplotlib
    if not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k2 = [r["k2"] for r in rows]
    distances = np.array([r["distances"] for r in rows])
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    left.plot(k2, [r["H"] for r in rows], marker="o")
    left.set(xlabel="k2", ylabel="final H", title=f"{scenario.name}: final H")
    for column, robot in enumerate(scenario.ids):
        right.plot(k2, distances[:, column], marker=".", label=f"robot {robot}")
    right.set(xlabel="k2", ylabel="distance to nearest observer, m", title="robots back off as k2 grows")
    right.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=HERE.parent / "scenarios/paper-fig3a.yaml")
    parser.add_argument("--k2", type=float, nargs="+", default=[1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    parser.add_argument("--out", default="sweep_k2.png", help="the figure (PNG)")
    parser.add_argument("--csv", help="also write the numbers here")
    args = parser.parse_args()
    scenario = umbra.load_scenario(args.scenario)
    rows = sweep(scenario, args.k2)
    if args.csv:
        write_csv(args.csv, scenario, rows)
    plot(args.out, scenario, rows)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
