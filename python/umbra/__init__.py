"""Umbra from Python: the exact maths and the reference simulation of
Carpin's "Distributed coverage while not being covered", with numpy arrays.

    import umbra
    scenario = umbra.load_scenario("scenarios/paper-fig3a.yaml")
    e = umbra.evaluate(scenario)               # H, cells, gradients, KKT at the starts
    run = umbra.simulate(scenario.replace(k2=5.0))
    run.trajectory.shape                       # (T, n, 2), metres
    run.write("runs/fig3b")                    # the run directory `umbra simulate` writes
    umbra.plot(run)                            # Fig. 3 style (matplotlib)

Units: metres, seconds, m/s; densities φ1, φ2 in 1/m² times their weights.
Bad input raises ValueError with the CLI's message.
"""
import os as _os

from ._core import Scenario
from .evaluation import AgentEvaluation, Evaluation, evaluate
from .plot import plot
from .run import Run, read_run, simulate

__all__ = ["Scenario", "load_scenario", "evaluate", "Evaluation", "AgentEvaluation", "simulate", "Run",
           "read_run", "plot"]


def load_scenario(path) -> Scenario:
    """Reads and validates a scenario file (docs/scenario.md).

    Raises FileNotFoundError when `path` does not exist and ValueError
    "FILE: FIELD (line L): PROBLEM" (the CLI's message) when it is not a valid
    scenario.
    """
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise FileNotFoundError(2, "no such scenario file", path)
    return Scenario.load(path)
