"""umbra.read_run: run directories of simulate, killed runs, bad directories; umbra.plot."""
import json
import os

import numpy as np
import pytest

import umbra
from conftest import SCENARIOS

def test_a_killed_run_keeps_every_whole_row(tmp_path):
    (tmp_path / "trajectory.csv").write_text("t,id,x,y\n0,2,1,1\n0,1,3,3\n0.5,1,3.5,3\n0.7,2,1.5,1\n0.9,1,4,")
    (tmp_path / "objective.csv").write_text("t,H\n0,-3\n0.5,-2\n0.9,-")
    run = umbra.read_run(tmp_path)
    assert run.summary is None and list(run.ids) == [1, 2]
    assert np.array_equal(run.times, [0, 0.5, 0.7])
    assert np.array_equal(run.trajectory[:, 0], [[3, 3], [3.5, 3], [3.5, 3]])
    assert np.array_equal(run.trajectory[:, 1], [[1, 1], [1, 1], [1.5, 1]])
    assert np.array_equal(run.H, [-3, -2]) and run.J is None


def test_the_summary_orders_the_robots(tmp_path):
    (tmp_path / "trajectory.csv").write_text("t,id,x,y\n0,4,1,1\n0,2,3,3\n")
    (tmp_path / "summary.json").write_text(json.dumps({"agents": [{"id": 4}, {"id": 2}]}))
    assert list(umbra.read_run(tmp_path).ids) == [4, 2]


def test_not_a_run_directory(tmp_path):
    with pytest.raises(FileNotFoundError, match="trajectory.csv"):
        umbra.read_run(tmp_path)
    (tmp_path / "trajectory.csv").write_text("time,robot\n")
    with pytest.raises(ValueError, match="t,id,x,y"):
        umbra.read_run(tmp_path)
    (tmp_path / "trajectory.csv").write_text("")
    with pytest.raises(ValueError, match="no header"):
        umbra.read_run(tmp_path)


def test_plot_draws_a_simulated_and_a_read_run(tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    run = umbra.simulate(SCENARIOS / "paper-fig3a.yaml")
    ax = umbra.plot(run)
    # region, 10 cells, 6 ▽, 2 △, and per robot a path, its start and its end
    assert len(ax.lines) == 1 + 10 + 6 + 2 + 3 * 10
    run.write(tmp_path / "run")
    ax = umbra.plot(umbra.read_run(tmp_path / "run"))
    assert len(ax.lines) == 3 * 10
    ax.figure.savefig(os.fspath(tmp_path / "fig.png"))
    assert (tmp_path / "fig.png").stat().st_size > 1000
