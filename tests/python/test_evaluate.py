"""umbra.evaluate equals `umbra eval --json` to the last bit."""
import numpy as np
import pytest

import umbra
from conftest import SCENARIOS, cli_error, cli_eval

MISSIONS = ["default", "paper-fig3a", "paper-fig3c", "detour", "two-robots", "hundred-robots"]


@pytest.mark.parametrize("name", MISSIONS)
def test_evaluate_at_the_starts_equals_the_cli(name):
    path = SCENARIOS / f"{name}.yaml"
    assert umbra.evaluate(umbra.load_scenario(path)).json == cli_eval(path)


def test_evaluate_equals_the_cli_on_random_missions(random_missions):
    for path in random_missions:
        assert umbra.evaluate(path).json == cli_eval(path), path


def test_a_sub_team_as_a_dict_equals_the_cli_positions_file(tmp_path):
    path = SCENARIOS / "paper-fig3a.yaml"
    team = {3: (6.25, 2.5), 7: (2.0 + 1.0 / 3.0, 2.75), 10: (4.0, 8.125)}
    csv = tmp_path / "positions.csv"
    csv.write_text("id,x,y\n" + "".join(f"{i},{x!r},{y!r}\n" for i, (x, y) in team.items()))
    e = umbra.evaluate(umbra.load_scenario(path), team)
    assert e.json == cli_eval(path, csv)
    assert list(e.ids) == [3, 7, 10]


def test_positions_in_robot_order_equal_the_same_dict():
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    moved = s.starts + np.array([0.25, -0.125])
    as_array = umbra.evaluate(s, moved)
    as_dict = umbra.evaluate(s, {i: tuple(p) for i, p in zip(s.ids, moved)})
    assert as_array.json == as_dict.json
    assert as_array.H != umbra.evaluate(s).H


def same_points(array, values):
    expected = np.array([[np.nan, np.nan] if v is None else v for v in values], dtype=np.float64)
    return np.array_equal(array, expected, equal_nan=True)


def check_arrays_equal_the_json(e):
    agents = e.json["agents"]
    assert list(e.ids) == [a["id"] for a in agents]
    for array, key in ((e.positions, "position"), (e.gradients, "gradient"), (e.directions, "direction"),
                       (e.centroids1, "centroid1"), (e.centroids2, "centroid2"),
                       (e.point_exposure_gradients, "point_exposure_gradient")):
        assert same_points(array, [a[key] for a in agents]), key
    for array, key in ((e.masses1, "mass1"), (e.masses2, "mass2"), (e.point_exposures, "point_exposure"),
                       (e.normalized_directions_m, "normalized_direction_m"), (e.kkt, "kkt")):
        assert np.array_equal(array, [a[key] for a in agents]), key
    for cell, a in zip(e.cells, agents):
        assert np.array_equal(cell, a["cell"])
    for agent, a in zip(e.agents, agents):
        assert agent.id == a["id"] and np.array_equal(agent.direction, a["direction"])
        for mine, key in ((agent.centroid1, "centroid1"), (agent.centroid2, "centroid2")):
            assert (mine is None and a[key] is None) or np.array_equal(mine, a[key]), key
        assert (agent.contacts, agent.constraints, agent.kkt) == (tuple(a["contacts"]), tuple(a["constraints"]), a["kkt"])
    assert (e.H, e.coverage, e.exposure, e.point_exposure, e.J) == tuple(
        e.json[k] for k in ("H", "coverage", "exposure", "point_exposure", "J"))


@pytest.mark.parametrize("name", MISSIONS)
def test_arrays_equal_the_json_object(name):
    check_arrays_equal_the_json(umbra.evaluate(SCENARIOS / f"{name}.yaml"))


def test_arrays_equal_the_json_object_on_random_missions(random_missions):
    for path in random_missions:
        s = umbra.load_scenario(path)
        check_arrays_equal_the_json(umbra.evaluate(s))
        # a team at a KKT point and with contacts: the converged end of the run
        check_arrays_equal_the_json(umbra.evaluate(s, umbra.simulate(s).final_positions))


def test_arrays_have_the_documented_shapes_and_dtypes():
    s = umbra.load_scenario(SCENARIOS / "default.yaml")
    e = umbra.evaluate(s)
    n = len(s.ids)
    for array in (e.positions, e.gradients, e.directions, e.centroids1, e.centroids2, e.point_exposure_gradients):
        assert array.shape == (n, 2) and array.dtype == np.float64
    for array in (e.masses1, e.masses2, e.point_exposures, e.normalized_directions_m):
        assert array.shape == (n,) and array.dtype == np.float64
    assert e.ids.dtype == np.int64 and e.kkt.dtype == bool and e.kkt.shape == (n,)
    assert len(e.cells) == n and len(e.agents) == n
    for a, cell in zip(e.agents, e.cells):
        assert cell.ndim == 2 and cell.shape[1] == 2 and cell.shape[0] >= 3 and cell.dtype == np.float64
        assert np.array_equal(a.cell, cell) and a.gradient.shape == (2,)
        assert a.multipliers.shape == (len(a.active_edges),)
    assert e.agent(s.ids[-1]).id == s.ids[-1]
    with pytest.raises(KeyError):
        e.agent(10**6)


@pytest.mark.parametrize("rows, python_positions", [
    ("id,x,y\n99,1.0,1.0\n", {99: (1.0, 1.0)}),
    ("id,x,y\n1,-5.0,1.0\n", {1: (-5.0, 1.0)}),
    ("id,x,y\n1,2.0,2.0\n2,2.1,2.0\n", {1: (2.0, 2.0), 2: (2.1, 2.0)}),
    ("id,x,y\n1,0.1,2.0\n", {1: (0.1, 2.0)}),
])
def test_bad_positions_raise_the_cli_message(rows, python_positions, tmp_path):
    path = tmp_path / "bodies.yaml"
    path.write_text((SCENARIOS / "two-robots.yaml").read_text() + "robot_radius_m: 0.2\n")
    csv = tmp_path / "positions.csv"
    csv.write_text(rows)
    expected = cli_error("eval", "--mission", path, "--positions", csv, "--json")
    with pytest.raises(ValueError) as error:
        umbra.evaluate(umbra.load_scenario(path), python_positions)
    # the CLI names the positions file, Python the argument
    assert str(error.value) == expected.replace(str(csv), "positions")


def test_positions_of_the_wrong_shape_raise_value_error():
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    with pytest.raises(ValueError, match=r"shape \(10, 2\)"):
        umbra.evaluate(s, np.zeros((9, 2)))
    with pytest.raises(ValueError, match=r"\(x, y\)"):
        umbra.evaluate(s, {1: (1.0, 2.0, 3.0)})
