#!/usr/bin/env python3
"""The Python package's overhead: umbra.evaluate against the same call in C++.

    /usr/bin/python3 bench/python_overhead.py [BUILD_DIR]   (default: build)

Writes random missions of 10 and 1000 robots (umbra random-mission), times
the C++ EvaluateTeam with and without its JSON object (bench_evaluate_team,
Google Benchmark) and, in this process, umbra.evaluate (the numbers as numpy
arrays) and umbra.evaluate(...).agents (every robot's details, through the
CLI's JSON object), all at the starts. Prints one table, microseconds per
call, and the overhead of umbra.evaluate over the C++ call.
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import timeit

build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
sys.path.insert(0, str(build / "python"))
import umbra  # noqa: E402


def missions(folder):
    paths = []
    for seed, robots in ((1, 10), (2, 1000)):
        path = folder / f"n{robots}.yaml"
        subprocess.run([build / "bin/umbra", "random-mission", "--seed", str(seed), "--robots", str(robots),
                        str(robots), "--radius", "0", "0", "--out", path], check=True)
        paths.append(path)
    return paths


def cpp_us(paths):
    """Google Benchmark, 5 repetitions: the fastest, as python_us takes."""
    out = subprocess.run([build / "bin/bench_evaluate_team", "--benchmark_format=json", "--benchmark_min_time=0.5",
                          "--benchmark_repetitions=5", *map(str, paths)], check=True, capture_output=True, text=True)
    best = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        if b.get("run_type") == "iteration":
            best[b["run_name"]] = min(best.get(b["run_name"], float("inf")), b["real_time"])
    return best


def python_us(call):
    timer = timeit.Timer(call)
    count, _ = timer.autorange()  # at least 0.2 s per repeat
    return min(timer.repeat(5, count)) / count * 1e6


def main():
    with tempfile.TemporaryDirectory() as folder:
        paths = missions(pathlib.Path(folder))
        cpp = cpp_us(paths)
        print(f"{'n':>6} {'C++ eval':>10} {'evaluate':>10} {'overhead':>9} {'C++ +JSON':>10} {'.agents':>10} "
              f"{'overhead':>9}")
        for path in paths:
            s = umbra.load_scenario(path)
            n = len(s.ids)
            arrays = python_us(lambda: umbra.evaluate(s))
            agents = python_us(lambda: umbra.evaluate(s).agents)
            plain, with_json = cpp[f"EvaluateTeam/n={n}"], cpp[f"EvaluateTeamJson/n={n}"]
            print(f"{n:>6} {plain:>10.1f} {arrays:>10.1f} {100 * (arrays / plain - 1):>8.1f}% {with_json:>10.1f} "
                  f"{agents:>10.1f} {100 * (agents / with_json - 1):>8.1f}%")


if __name__ == "__main__":
    main()
