"""Errors: scenario values out of range and bad arguments raise squeal.ScenarioError (a
ValueError) with the JSON path or argument name and the allowed range, as the command line
names them; files that cannot be read raise OSError."""

import json

import pytest
import squeal

from conftest import SCENARIO, run_cli


def inner(root):
    return json.loads((root / SCENARIO).read_text())


def test_scenario_error_is_a_value_error():
    assert issubclass(squeal.ScenarioError, ValueError)


def test_a_value_out_of_range_names_its_path_and_range_as_validate_does(root, tmp_path, squeal_bin):
    d = inner(root)
    d["contacts"][0]["normal_force_kn"] = -3
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    (tmp_path / "wheel.json").symlink_to(root / "fixtures/curve18m/wheel.json")
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.Scenario(bad).validate()
    assert e.value.path == "contacts[0].normal_force_kn"
    assert e.value.allowed == "[0, 500] kN"
    assert "-3 is outside" in e.value.message
    # The same one-line message as `squeal validate`.
    import subprocess

    cli = subprocess.run([str(squeal_bin), "validate", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"error: {e.value}"


def test_a_distribution_reaching_outside_the_range_names_the_key(root):
    d = inner(root)
    d["speed_m_s"] = {"N": [1.0, 1.0]}
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.Scenario(d, base=root / "fixtures/curve18m").validate()
    assert e.value.path == "speed_m_s.N"
    assert e.value.allowed is not None and e.value.allowed in str(e.value)


def test_an_unknown_key_is_refused_at_once_with_its_path(root):
    d = inner(root)
    d["contacts"][1]["normal_forse_kn"] = 1
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.Scenario(d, base=root / "fixtures/curve18m")
    assert e.value.path.startswith("contacts[1]")
    assert "normal_forse_kn" in str(e.value)
    assert e.value.allowed is None


@pytest.mark.parametrize(
    "kwargs, path",
    [
        ({"cases": 0}, "cases"),
        ({"cases": 10_000_001}, "cases"),
        ({"threads": 0}, "threads"),
        ({"threads": 257}, "threads"),
        ({"tones": [0.5]}, "tones"),
        ({"tone_tolerance": 1.0}, "tone_tolerance"),
    ],
)
def test_bad_arguments_name_the_argument_and_its_range(kwargs, path):
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.sweep(squeal.Scenario(), **kwargs)
    assert e.value.path == path
    assert str(e.value).startswith(f"{path}: ")
    assert e.value.allowed is not None and "allowed range" not in e.value.allowed


def test_a_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        squeal.Scenario(tmp_path / "nowhere.json")


def test_save_refuses_a_folder_holding_other_files_unless_forced(tmp_path):
    result = squeal.sweep(cases=2, seed=1)
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(RuntimeError, match="force"):
        result.save(tmp_path, figures=False)
    result.save(tmp_path, force=True, figures=False)
    assert (tmp_path / "manifest.json").exists() and (tmp_path / "notes.txt").exists()
