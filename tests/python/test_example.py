"""examples/sweep_k2.py runs headless and tells the paper's (a) -> (b) story."""
import csv
import os
import subprocess
import sys

from conftest import SOURCE


def test_sweep_k2_runs_headless_and_robots_back_off_as_k2_grows(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    done = subprocess.run([sys.executable, SOURCE / "examples/sweep_k2.py", "--k2", "2", "5", "--out",
                           tmp_path / "sweep.png", "--csv", tmp_path / "sweep.csv"],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "sweep.png").stat().st_size > 1000
    with open(tmp_path / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["k2"]) for r in rows] == [2.0, 5.0]
    a, b = rows
    # Sec. VI: with a larger k2 the robots beside an observer stop farther from it
    for robot in ("1", "5", "7", "9"):
        assert float(b[f"distance_{robot}"]) > float(a[f"distance_{robot}"]), robot
    assert all(r["converged"] == "True" for r in rows)
