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


@pytest.mark.parametrize(
    "part, key, value, allowed",
    [
        ("mesh", "element_size_mm", -1.0, "a finite number in (0, 10000]"),
        ("contact_point", "z_mm", 1e5, "a finite number in [-10000, 10000]"),
        ("geometry", "bogus", 1.0, None),
    ],
)
def test_a_bad_section_names_its_field_and_range_as_the_command_line(
    root, tmp_path, squeal_bin, part, key, value, allowed
):
    section = json.loads((root / SECTION).read_text())
    section[part][key] = value
    bad = tmp_path / "section.json"
    bad.write_text(json.dumps(section))
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.wheel_fe(bad)
    assert e.value.path == f"{part}.{key}"
    assert e.value.allowed == allowed
    import subprocess

    out = subprocess.run([str(squeal_bin), "wheel-fe", str(bad), "--out", str(tmp_path / "w.json")],
                         capture_output=True, text=True)
    assert out.returncode != 0
    assert str(e.value) in out.stderr
