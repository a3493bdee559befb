"""damping gives the study of ``squeal damping`` (its damping.json, saved or as attributes)
for the same scenario, seed and multipliers; its arguments are checked as the flags are."""

import json

import pytest
import squeal

from conftest import run_cli


def test_damping_is_the_study_of_squeal_damping(tmp_path, squeal_bin):
    cli = tmp_path / "cli"
    run_cli(squeal_bin, "damping", "--out", cli, "--cases", 8, "--seed", 2,
            "--mode", "2480:15", "--mode", "1420:5")
    result = squeal.damping(modes={2480: 15, 1420: 5}, cases=8, seed=2)
    py = tmp_path / "py"
    result.save(py)
    want = json.loads((cli / "damping.json").read_text())
    assert json.loads((py / "damping.json").read_text()) == want
    assert result.report.to_dict() == want
    assert result.cases == 8 and result.before == result.report.before


@pytest.mark.parametrize(
    "kwargs, path",
    [({"modes": {2480: 0}}, "mode FACTOR"), ({"modes": {0.5: 2}}, "mode HZ"),
     ({"search": True, "target": 2.0}, "target"), ({"search": True, "max_factor": 1.0}, "max_factor")],
)
def test_damping_arguments_are_range_checked(kwargs, path):
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.damping(**kwargs)
    assert e.value.path == path and e.value.allowed is not None


def test_damping_needs_modes_or_a_search():
    with pytest.raises(ValueError):
        squeal.damping()
    with pytest.raises(ValueError):
        squeal.damping(modes={2480: 15}, search=True)
