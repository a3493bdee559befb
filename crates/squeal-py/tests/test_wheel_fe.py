"""wheel_fe gives the modal model ``squeal wheel-fe`` writes for the same section, and its
table of modes; max_hz is checked as the flag is."""

import json

import numpy as np
import pytest
import squeal

from conftest import run_cli

SECTION = "fixtures/curve18m/wheel-section.json"


def test_wheel_fe_is_the_model_of_squeal_wheel_fe(root, tmp_path, squeal_bin):
    out = tmp_path / "wheel.json"
    table = run_cli(squeal_bin, "wheel-fe", SECTION, "--out", out).stdout
    fe = squeal.wheel_fe(SECTION)
    assert fe.model == json.loads(out.read_text())
    elastic = fe.modes[~fe.modes["rigid_body"]]
    assert len(table.strip().splitlines()) == 1 + len(elastic)
    assert fe.modes.dtype["frequency_hz"] == np.float64 and fe.modes.dtype["family"].kind == "U"
    assert len(elastic) > 0 and np.all(elastic["frequency_hz"] > 0)
    # The model runs in a scenario.
    d = squeal.Scenario("fixtures/curve18m/inner.json").to_dict()
    d["wheel"]["modal_model"] = fe.model
    squeal.Scenario(d).validate()


def test_max_hz_is_range_checked(root):
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.wheel_fe(SECTION, max_hz=0.0)
    assert e.value.path == "max_hz" and e.value.allowed == "(0, 1e6] Hz"
