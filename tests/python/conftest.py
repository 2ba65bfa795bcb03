"""Shared fixtures: the `umbra` CLI the package is compared against, the
source tree's scenarios, and missions nobody tuned (umbra random-mission)."""
import json
import os
import pathlib
import subprocess

import pytest

CLI = os.environ["UMBRA_CLI"]
SOURCE = pathlib.Path(os.environ["UMBRA_SOURCE_DIR"])
SCENARIOS = SOURCE / "scenarios"


def run_cli(*args, check=True):
    """Runs `umbra ARGS`; returns the CompletedProcess (text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    if check and done.returncode not in (0, 1):
        raise AssertionError(f"umbra {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
    return done


def cli_error(verb, *args):
    """The message of `umbra VERB ARGS` failing with bad input (exit 2)."""
    done = run_cli(verb, *args, check=False)
    assert done.returncode == 2, done.stderr
    prefix = f"umbra {verb}: error: "
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), done.stderr
    return line[len(prefix):]


def cli_eval(mission, positions=None):
    args = ["eval", mission, "--json"]
    if positions is not None:
        args += ["--positions", positions]
    return json.loads(run_cli(*args).stdout)


@pytest.fixture(scope="session")
def random_missions(tmp_path_factory):
    """Seeded random missions (regions, densities, starts, bodies)."""
    folder = tmp_path_factory.mktemp("random")
    paths = []
    for seed in (3, 11, 29):
        path = folder / f"seed-{seed}.yaml"
        run_cli("random-mission", "--seed", seed, "--out", path)
        paths.append(path)
    return paths


def pytest_sessionfinish(session, exitstatus):
    """A skipped test is not a pass: it fails its suite (CI's rule)."""
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None and reporter.stats.get("skipped") and exitstatus == 0:
        session.exitstatus = 1
