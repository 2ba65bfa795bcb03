"""`umbra.evaluate`: the `umbra eval --json` contract as numpy arrays."""
from collections.abc import Mapping
from dataclasses import dataclass
import os

import numpy as np

from . import _core


def _point(value):
    return None if value is None else np.asarray(value, dtype=np.float64)


@dataclass(frozen=True)
class AgentEvaluation:
    """One robot's terms (Eq. 1, 3, 7) and control (Sec. V). Metres unless said."""
    id: int
    position: np.ndarray            #: (2,)
    cell: np.ndarray                #: (k, 2) its Voronoi cell clipped to E, counter-clockwise
    mass1: float                    #: A1(V_i) = ∫ φ1 over the cell
    centroid1: np.ndarray | None    #: (2,) CM1(V_i); None for zero mass
    mass2: float                    #: A2(V_i)
    centroid2: np.ndarray | None    #: (2,) CM2(V_i)
    gradient: np.ndarray            #: (2,) ∇_i H (Eq. 7; ∇_i J with path_exposure_weight > 0)
    direction: np.ndarray           #: (2,) d_i, the projected gradient
    active_edges: tuple             #: region edges active after drops
    multipliers: np.ndarray         #: (len(active_edges),) λ of each active edge
    contacts: tuple                 #: ids of robots whose bodies touch this one
    constraints: tuple              #: every active constraint: dicts with kind, multiplier, gap_m
    cluster_size: int               #: robots in its contact cluster (1 alone)
    kkt: bool                       #: at a KKT point (Sec. V.A)
    zeta: float | None              #: ζ_i
    residual: np.ndarray | None     #: (2,) the Eq. 8 residual
    normalized_direction_m: float   #: |d_i| over the team's scale, m
    point_exposure: float           #: φ2(x_i)
    point_exposure_gradient: np.ndarray  #: (2,) ∇φ2(x_i)

    @classmethod
    def from_json(cls, a, team, row):
        """From the CLI's agent object `a`, row `row` of Evaluation `team`
        (its arrays give the numbers, as views)."""
        def point(array):
            return None if np.isnan(array[row, 0]) else array[row]
        return cls(id=a["id"], position=team.positions[row], cell=team.cells[row], mass1=a["mass1"],
                   centroid1=point(team.centroids1), mass2=a["mass2"], centroid2=point(team.centroids2),
                   gradient=team.gradients[row], direction=team.directions[row],
                   active_edges=tuple(a["active_edges"]), multipliers=np.asarray(a["multipliers"], dtype=np.float64),
                   contacts=tuple(a["contacts"]), constraints=tuple(a["constraints"]),
                   cluster_size=a["cluster_size"], kkt=a["kkt"], zeta=a["zeta"], residual=_point(a["residual"]),
                   normalized_direction_m=a["normalized_direction_m"], point_exposure=a["point_exposure"],
                   point_exposure_gradient=team.point_exposure_gradients[row])


class Evaluation:
    """The team's objective and every robot's terms, as `umbra eval --json`.

    Scalars: H (Eq. 1) = k1·coverage - k2·exposure, with coverage =
    -Σ_i ∫_Vi |q - x_i|² φ1 and exposure = -Σ_i ∫_Vi |q - x_i|² φ2 (m² times
    the densities' mass); point_exposure (Σ_i φ2(x_i)) and J (H -
    k3·point_exposure).
    Arrays, one row per robot in the order of the positions given: ids (n,)
    int64; positions, gradients (Eq. 7), directions (d_i), centroids1,
    centroids2 (NaN where a cell has no mass) and point_exposure_gradients
    (∇φ2(x_i)), (n, 2) float64; masses1, masses2, point_exposures (φ2(x_i)),
    normalized_directions_m, (n,) float64; kkt (n,) bool; cells, a list of
    (k, 2) polygons, counter-clockwise.
    agents (one AgentEvaluation each, with the active constraints) and json
    (the CLI's object itself, dicts and lists) are built when first read.
    """

    _ARRAYS = ("ids", "positions", "gradients", "directions", "centroids1", "centroids2",
               "point_exposure_gradients", "masses1", "masses2", "point_exposures", "normalized_directions_m",
               "kkt", "cells")

    def __init__(self, result):
        self._result = result
        self.H = result.H
        self.coverage = result.coverage
        self.exposure = result.exposure
        self.point_exposure = result.point_exposure
        self.J = result.J
        for name in self._ARRAYS:
            setattr(self, name, getattr(result, name))
        self._json = None
        self._agents = None

    @property
    def json(self):
        """The `umbra eval --json` object."""
        if self._json is None:
            self._json = self._result.json()
        return self._json

    @property
    def agents(self):
        """tuple of AgentEvaluation, in robot order."""
        if self._agents is None:
            self._agents = tuple(AgentEvaluation.from_json(a, self, row) for row, a in enumerate(self.json["agents"]))
        return self._agents

    def agent(self, robot_id) -> AgentEvaluation:
        """The terms of robot `robot_id`; KeyError when it was not evaluated."""
        rows = np.flatnonzero(self.ids == robot_id)
        if len(rows) == 0:
            raise KeyError(f"robot {robot_id} was not evaluated")
        return self.agents[rows[0]]

    def __repr__(self):
        return f"<umbra.Evaluation H={self.H:.10g} of {len(self.ids)} robots, {int(self.kkt.sum())} at KKT>"


def evaluate(scenario, positions=None) -> Evaluation:
    """H, coverage, exposure, J and every robot's cell, masses, centroids,
    gradient, projected direction, active constraints, multipliers and KKT
    flag, as `umbra eval --json`.

    scenario: a Scenario, or the path of a scenario file.
    positions: None (the starts); an (n, 2) array in the scenario's robot
    order, metres; or a dict id -> (x, y) for a sub-team (the others absent).
    Raises ValueError, naming the robot, for an id not in the mission, a robot
    outside the region, a body reaching outside it, or two bodies overlapping.
    """
    if isinstance(scenario, (str, os.PathLike)):
        from . import load_scenario
        scenario = load_scenario(scenario)
    if positions is None:
        ids, points = scenario.ids, scenario.starts
    elif isinstance(positions, Mapping):
        ids = [int(k) for k in positions]
        points = [tuple(v) for v in positions.values()]
        if any(len(p) != 2 for p in points):
            raise ValueError("positions: every value of the dict must be (x, y)")
        points = np.array(points, dtype=np.float64).reshape(len(ids), 2)
    else:
        ids = scenario.ids
        points = np.asarray(positions, dtype=np.float64)
        if points.shape != (len(ids), 2):
            raise ValueError(f"positions: expected an array of shape ({len(ids)}, 2) in robot order, "
                             f"got {points.shape}")
    return Evaluation(_core.evaluate(scenario, ids, points))
