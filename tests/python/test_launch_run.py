"""umbra.read_run on a run of the distributed runtime (`umbra launch`)."""
import numpy as np

import umbra
from conftest import SCENARIOS, SOURCE, run_cli

LAUNCH_DOMAIN = 165  # this suite's own DDS domain


def test_a_launch_run_reads_with_each_robot_on_the_common_clock(tmp_path):
    out = tmp_path / "launch"
    env_profiles = SOURCE / "transport/profiles/umbra_profiles.xml"
    done = run_cli("launch", SCENARIOS / "two-robots.yaml", "--out", out, "--domain", LAUNCH_DOMAIN,
                   "--transport", "local", "--profiles", env_profiles, "--quiet")
    assert done.returncode == 0, done.stderr
    run = umbra.read_run(out)
    assert run.summary["mode"] != "simulate" and list(run.ids) == [1, 2]
    rows = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    assert len(run.times) == len(np.unique(rows[:, 0]))
    # every robot's last pose at or before each time, NaN before its first
    for column, robot in enumerate(run.ids):
        own = rows[rows[:, 1] == robot]
        assert np.array_equal(run.trajectory[np.isin(run.times, own[:, 0]), column], own[:, 2:4])
        assert np.all(np.isnan(run.trajectory[run.times < own[0, 0], column]))
    finals = {a["id"]: a["final"] for a in run.summary["agents"]}
    assert np.allclose(run.final_positions, [finals[i] for i in run.ids], atol=0.05)
    assert run.H.shape == run.objective_times.shape and run.objective_times.size > 0
    run.write(tmp_path / "copy")
    assert (tmp_path / "copy" / "summary.json").read_text() == (out / "summary.json").read_text()
