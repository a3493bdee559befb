"""creep and mobility give the numbers of ``squeal creep`` and ``squeal mobility``; the
mobility arrays are complex, in the documented DOF order, of the documented shapes."""

import csv
import json

import numpy as np
import pytest
import squeal

from conftest import run_cli


def test_creep_is_the_record_of_squeal_creep(root, squeal_bin):
    path = "fixtures/creep/tread.json"
    cli = json.loads(run_cli(squeal_bin, "creep", path).stdout)
    assert squeal.creep(path).to_dict() == cli
    from_dict = squeal.creep(json.loads((root / path).read_text())).to_dict()
    assert from_dict.pop("input_sha256") != cli.pop("input_sha256")
    assert from_dict == cli


def test_creep_errors_name_the_field(root):
    d = json.loads((root / "fixtures/creep/tread.json").read_text())
    d["normal_force_n"] = -1
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.creep(d)
    assert e.value.path == "normal_force_n" and e.value.allowed is not None


@pytest.fixture(scope="module")
def cli_mobility(tmp_path_factory, squeal_bin):
    out = tmp_path_factory.mktemp("mobility")
    run_cli(squeal_bin, "mobility", "--out", out, "--points", 40)
    with open(out / "mobility.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def test_mobility_is_the_csv_of_squeal_mobility(cli_mobility):
    m = squeal.mobility(points=40)
    n, f = len(m.dofs), len(m.frequency_hz)
    assert m.dofs == ["x1", "y1", "z1", "s1", "x2", "y2", "z2", "s2"]
    for part in ("wheel", "rail", "contact", "total"):
        y = getattr(m, part)
        assert y.shape == (f, n, n) and y.dtype == np.complex128
    assert m.wheel_ref.shape == m.rail_ref.shape == (f, 6, 6)
    freqs = sorted({float(r["frequency_hz"]) for r in cli_mobility})
    assert m.frequency_hz.tolist() == sorted(m.frequency_hz.tolist()) == freqs
    index = {float(v): k for k, v in enumerate(m.frequency_hz)}
    for r in cli_mobility:
        k = index[float(r["frequency_hz"])]
        names = m.point_dofs if r["part"].endswith("_ref") else m.dofs
        i, j = names.index(r["row"]), names.index(r["col"])
        value = getattr(m, r["part"])[k, i, j]
        assert value == complex(float(r["re"]), float(r["im"])), r


def test_mobility_at_given_frequencies_and_its_errors():
    m = squeal.mobility(squeal.Scenario(), [300.0, 1000.0])
    assert m.frequency_hz.tolist() == [300.0, 1000.0]
    # The total is the sum of its parts (Eq. 3.1), added as the Rust code adds them.
    assert np.array_equal(m.total, m.wheel + (m.rail + m.contact))
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.mobility(frequencies=[500.0, -1.0])
    assert e.value.path == "frequencies[1]"
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.mobility(points=1)
    assert e.value.path == "points"
