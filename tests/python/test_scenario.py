"""umbra.Scenario and load_scenario: the CLI's validation and messages."""
import numpy as np
import pytest

import umbra
from conftest import SCENARIOS, cli_error

BUNDLED = sorted(SCENARIOS.glob("*.yaml"))

BAD = {
    "negative k2": "k2: -1.0\n",
    "start outside": "robots:\n  - {id: 1, start: [20.0, 1.0]}\n  - {id: 2, start: [2.0, 2.0]}\n",
    "overlapping bodies": "robot_radius_m: 0.5\nrobots:\n  - {id: 1, start: [2.0, 2.0]}\n  - {id: 2, start: [2.5, 2.0]}\n",
    "unknown field": "colour: red\n",
    "duplicate id": "robots:\n  - {id: 1, start: [2.0, 2.0]}\n  - {id: 1, start: [3.0, 3.0]}\n",
    "no region": None,
}

BASE = """name: bad
region: [[0, 0], [10, 0], [10, 10], [0, 10]]
interest:
  - {mean: [5, 5], sigma2: 0.5, weight: 1.0}
avoid:
  - {mean: [1, 1], sigma2: 0.1, weight: 0.1}
"""
ROBOTS = "robots:\n  - {id: 1, start: [2.0, 2.0]}\n  - {id: 2, start: [7.0, 7.0]}\n"


def bad_yaml(case):
    extra = BAD[case]
    if extra is None:
        return "name: bad\nk1: 1.0\n" + ROBOTS
    return BASE + extra + ("" if "robots:" in extra else ROBOTS)


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: p.stem)
def test_bundled_scenarios_load_with_documented_shapes(path):
    s = umbra.load_scenario(path)
    n = len(s.ids)
    assert n > 0 and all(isinstance(i, int) for i in s.ids)
    assert s.starts.shape == (n, 2) and s.starts.dtype == np.float64
    assert s.radii.shape == (n,) and s.max_speeds.shape == (n,)
    assert s.region.ndim == 2 and s.region.shape[1] == 2 and s.region.shape[0] >= 3
    for component in s.interest + s.avoid:
        assert component["mean"].shape == (2,) and component["covariance"].shape == (2, 2)
        assert component["weight"] > 0


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenarios_raise_value_error_with_the_cli_message(case, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(bad_yaml(case))
    expected = cli_error("simulate", path, "--out", tmp_path / "run")
    with pytest.raises(ValueError) as from_file:
        umbra.load_scenario(path)
    assert str(from_file.value) == expected
    with pytest.raises(ValueError) as from_text:
        umbra.Scenario.from_yaml(path.read_text(), str(path))
    assert str(from_text.value) == expected


def test_missing_file_raises_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError):
        umbra.load_scenario(tmp_path / "absent.yaml")


def test_yaml_round_trip_is_exact():
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    again = umbra.Scenario.from_yaml(s.to_yaml())
    assert again.to_yaml() == s.to_yaml()
    assert np.array_equal(again.starts, s.starts)


def test_replace_changes_only_the_named_fields():
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    changed = s.replace(k2=5.0, name="fig3b")
    assert (changed.k2, changed.name, changed.k1) == (5.0, "fig3b", s.k1)
    assert np.array_equal(changed.starts, s.starts)
    # H = k1·coverage - k2·exposure; the integrals themselves do not depend on k2
    a, b = umbra.evaluate(s), umbra.evaluate(changed)
    assert (b.coverage, b.exposure) == (a.coverage, a.exposure)
    assert b.H == pytest.approx(s.k1 * a.coverage - 5.0 * a.exposure, rel=1e-14)
    assert a.H == pytest.approx(s.k1 * a.coverage - s.k2 * a.exposure, rel=1e-14)
    moved = s.replace(starts=s.starts + 0.1)
    assert np.allclose(moved.starts, s.starts + 0.1, rtol=0, atol=1e-15)


@pytest.mark.parametrize("fields, named", [({"k2": -1.0}, "k2"), ({"k1": float("nan")}, "k1"),
                                           ({"max_time_s": 0.0}, "max_time_s"),
                                           ({"starts": np.full((10, 2), 50.0)}, "robots[0].start")])
def test_replace_validates_like_a_scenario_file(fields, named):
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    with pytest.raises(ValueError, match=named.replace("[", r"\[").replace("]", r"\]")):
        s.replace(**fields)


def test_replace_rejects_starts_of_the_wrong_shape():
    s = umbra.load_scenario(SCENARIOS / "paper-fig3a.yaml")
    with pytest.raises(ValueError, match="starts"):
        s.replace(starts=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="starts"):
        s.replace(starts=np.zeros(20))
