"""umbra.simulate equals `umbra simulate`: the same numbers and the same files."""
import json

import numpy as np
import pytest

import umbra
from conftest import SCENARIOS, run_cli

FILES = ["trajectory.csv", "objective.csv", "figure.svg", "replay.html"]


def same_run_directory(cli_dir, python_dir):
    for name in FILES:
        assert (python_dir / name).read_bytes() == (cli_dir / name).read_bytes(), name
    cli, py = (json.loads((d / "summary.json").read_text()) for d in (cli_dir, python_dir))
    cli.pop("wall_time_s"), py.pop("wall_time_s")
    assert py == cli


@pytest.mark.parametrize("name", ["two-robots", "detour", "paper-fig3b"])
def test_simulate_writes_the_cli_run_directory(name, tmp_path):
    path = SCENARIOS / f"{name}.yaml"
    done = run_cli("simulate", path, "--out", tmp_path / "cli", "--quiet")
    run = umbra.simulate(path)
    assert done.returncode == (0 if run.summary["converged"] else 1)
    run.write(tmp_path / "python")
    same_run_directory(tmp_path / "cli", tmp_path / "python")


def test_simulate_equals_the_cli_on_random_missions(random_missions, tmp_path):
    for index, path in enumerate(random_missions):
        run_cli("simulate", path, "--out", tmp_path / f"cli-{index}", "--quiet", "--shade", 20)
        umbra.simulate(path, shade=20).write(tmp_path / f"python-{index}")
        same_run_directory(tmp_path / f"cli-{index}", tmp_path / f"python-{index}")


def test_arrays_are_the_recorded_run(tmp_path):
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    run = umbra.simulate(s)
    frames, n = len(run.times), len(s.ids)
    assert run.trajectory.shape == (frames, n, 2) and run.trajectory.dtype == np.float64
    for column in (run.H, run.coverage, run.exposure, run.exposure_rate, run.J, run.objective_times):
        assert column.shape == (frames,) and column.dtype == np.float64
    assert np.array_equal(run.trajectory[0], s.starts)
    finals = np.array([a["final"] for a in run.summary["agents"]])
    assert np.array_equal(run.final_positions, finals)
    assert run.H[-1] == run.summary["H_final"] and run.times[-1] == run.summary["time_s"]
    assert np.all(np.diff(run.times) > 0) and run.summary["steps"] == frames - 1
    # read back from the CLI's files: the same numbers to the last bit
    run_cli("simulate", SCENARIOS / "paper-fig3a.yaml", "--out", tmp_path / "cli", "--quiet")
    read = umbra.read_run(tmp_path / "cli")
    assert list(read.ids) == list(run.ids)
    assert np.array_equal(read.trajectory, run.trajectory) and np.array_equal(read.times, run.times)
    assert np.array_equal(read.H, run.H) and np.array_equal(read.J, run.J)


def test_arrays_are_read_only_views_of_the_record():
    run = umbra.simulate(SCENARIOS / "two-robots.yaml")
    assert not run.trajectory.flags.writeable and run.trajectory.base is not None
    with pytest.raises(ValueError):
        run.trajectory[0, 0, 0] = 1.0
    assert np.shares_memory(run.H, run._result.H)


def test_max_time_cuts_the_run_short():
    run = umbra.simulate(SCENARIOS / "default.yaml", max_time_s=2.0)
    assert run.summary["outcome"] == "not_converged"
    assert 2.0 <= run.times[-1] < 2.0 + 1.5 / run.scenario.rate_hz


def test_simulate_rejects_bad_arguments():
    with pytest.raises(ValueError, match="shade"):
        umbra.simulate(SCENARIOS / "two-robots.yaml", shade=401)
    with pytest.raises(ValueError, match="max_time_s"):
        umbra.simulate(SCENARIOS / "two-robots.yaml", max_time_s=-1.0)
