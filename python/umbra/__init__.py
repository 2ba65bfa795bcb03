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
import sys as _sys

from . import _build


def _import_numpy():
    """numpy, else the build interpreter's numpy when this Python has the same
    version (appended to sys.path: it fills a gap, it overrides nothing)."""
    try:
        import numpy  # noqa: F401
    except ImportError:
        if _sys.version_info[:2] != _build.PYTHON_VERSION or not _os.path.isdir(_build.NUMPY_SITE):
            raise
        _sys.path.append(_build.NUMPY_SITE)
        import numpy  # noqa: F401


try:
    _import_numpy()
    from ._core import Scenario
except ImportError as _error:
    raise ImportError(f"umbra needs numpy and its extension module, built for {_build.PYTHON_BUILT_FOR}; "
                      f"this is {_sys.executable} (Python {_sys.version.split()[0]}): {_error}. On Debian use "
                      "/usr/bin/python3 with python3-numpy, or rebuild with -DPython_EXECUTABLE=...") from _error
from .evaluation import AgentEvaluation, Evaluation, evaluate  # noqa: E402
from .plot import plot  # noqa: E402
from .run import Run, read_run, simulate  # noqa: E402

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
