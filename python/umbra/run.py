"""Runs: `umbra.simulate` in this process, `umbra.read_run` for any run directory."""
import csv
import json
import os
import shutil

import numpy as np

from . import _core

_OBJECTIVE_COLUMNS = ("H", "coverage", "exposure", "exposure_rate", "J")


class Run:
    """One run, from `simulate` or from a run directory (`read_run`).

    ids: (n,) robot ids, in the order of trajectory's second axis.
    times: (T,) s; trajectory: (T, n, 2) m, every robot's last pose at or
    before each time (NaN before its first pose: launch runs record each
    robot's poses as they come).
    objective_times: (K,) s, and H, coverage, exposure, exposure_rate, J: (K,)
    the objective's rows (for `simulate` the same times as the trajectory;
    None for a column the run did not record).
    summary: summary.json as a dict (None when the run has none).
    scenario: the Scenario (simulate), or None (read_run).
    Arrays of a simulated run are read-only views of its record.
    """

    def __init__(self, *, ids, times, trajectory, objective_times, objective, summary, scenario=None,
                 path=None, result=None):
        self.ids = np.asarray(ids, dtype=np.int64)
        self.times = times
        self.trajectory = trajectory
        self.objective_times = objective_times
        for name in _OBJECTIVE_COLUMNS:
            setattr(self, name, objective.get(name))
        self.summary = summary
        self.scenario = scenario
        self.path = path
        self._result = result

    @property
    def final_positions(self) -> np.ndarray:
        """(n, 2) m, every robot's last position."""
        return self.trajectory[-1]

    @property
    def figure_svg(self):
        """figure.svg's text (simulated runs), else None."""
        return None if self._result is None else self._result.figure_svg

    def write(self, directory) -> None:
        """Writes the run directory: for a simulated run the files `umbra
        simulate --out DIR` writes (trajectory.csv, objective.csv, figure.svg,
        replay.html, summary.json); for a run read from disk, a copy of it."""
        directory = os.fspath(directory)
        if self._result is not None:
            self._result.write(directory)
        else:
            shutil.copytree(self.path, directory, dirs_exist_ok=True)

    def __repr__(self):
        outcome = (self.summary or {}).get("outcome", "?")
        return f"<umbra.Run {len(self.ids)} robots, {len(self.times)} frames, {outcome}>"


def simulate(scenario, *, max_time_s=None, shade=0) -> Run:
    """Runs `umbra simulate` (the single-process reference) and returns the run.

    scenario: a Scenario or the path of a scenario file. max_time_s overrides
    the scenario's simulated time budget (s). shade: N > 0 shades k1·φ1 - k2·φ2
    on N×N cells in figure.svg, as --shade. The GIL is released while it runs;
    Ctrl-C raises KeyboardInterrupt between steps.
    """
    if isinstance(scenario, (str, os.PathLike)):
        from . import load_scenario
        scenario = load_scenario(scenario)
    if max_time_s is not None:
        scenario = scenario.replace(max_time_s=max_time_s)
    result = _core.simulate(scenario, shade)
    objective = {name: getattr(result, name) for name in _OBJECTIVE_COLUMNS}
    times = result.times
    return Run(ids=scenario.ids, times=times, trajectory=result.trajectory, objective_times=times,
               objective=objective, summary=result.summary, scenario=result.scenario, result=result)


def _rows(path):
    """The CSV's header and its rows of floats; rows that do not parse (a
    run killed mid-row) are skipped, as the replay does."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise ValueError(f"{path}: no header")
        rows = []
        for row in reader:
            try:
                values = [float(cell) for cell in row]
            except ValueError:
                continue
            if len(values) == len(header):
                rows.append(values)
    return header, np.array(rows, dtype=np.float64).reshape(len(rows), len(header))


def _robot_order(pose_ids, summary):
    """The summary's agent order when it lists exactly the robots that have
    poses (simulate lists them in scenario order), else ascending ids."""
    present = sorted(set(int(i) for i in pose_ids))
    listed = [a.get("id") for a in (summary or {}).get("agents", []) if isinstance(a, dict)]
    return listed if sorted(listed) == present else present


def _resample(table, ids):
    """Every robot's last pose at or before each pose time: (T,), (T, n, 2)."""
    times = np.unique(table[:, 0])
    trajectory = np.full((len(times), len(ids), 2), np.nan)
    for column, robot in enumerate(ids):
        own = table[table[:, 1] == robot]
        own = own[np.argsort(own[:, 0], kind="stable")]
        index = np.searchsorted(own[:, 0], times, side="right") - 1
        known = index >= 0
        trajectory[known, column] = own[index[known], 2:4]
    return times, trajectory


def read_run(directory) -> Run:
    """Reads a run directory of `umbra simulate`, `umbra launch` or
    `umbra supervise` (trajectory.csv, objective.csv, summary.json).

    Raises FileNotFoundError naming trajectory.csv when the directory has
    none, ValueError when a CSV has no header or lacks its columns.
    """
    directory = os.fspath(directory)
    trajectory_csv = os.path.join(directory, "trajectory.csv")
    if not os.path.exists(trajectory_csv):
        raise FileNotFoundError(2, "not a run directory: no trajectory.csv", trajectory_csv)
    header, poses = _rows(trajectory_csv)
    if header[:4] != ["t", "id", "x", "y"]:
        raise ValueError(f"{trajectory_csv}: header {','.join(header)} is not t,id,x,y")
    summary = None
    summary_json = os.path.join(directory, "summary.json")
    if os.path.exists(summary_json):
        with open(summary_json) as f:
            summary = json.load(f)
    ids = _robot_order(poses[:, 1], summary)
    times, trajectory = _resample(poses, ids)
    objective_times, objective = np.empty(0), {}
    objective_csv = os.path.join(directory, "objective.csv")
    if os.path.exists(objective_csv):
        header, rows = _rows(objective_csv)
        if not header or header[0] != "t":
            raise ValueError(f"{objective_csv}: header {','.join(header)} does not start with t")
        objective_times = rows[:, 0]
        objective = {name: rows[:, header.index(name)] for name in _OBJECTIVE_COLUMNS if name in header}
    return Run(ids=ids, times=times, trajectory=trajectory, objective_times=objective_times,
               objective=objective, summary=summary, path=directory)
