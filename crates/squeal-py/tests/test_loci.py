"""loci gives the numbers of ``squeal loci`` (loci.csv, the crossings of loci.json) as a
complex array, one column per tracked locus; its arguments are checked as the flags are."""

import csv
import json

import numpy as np
import pytest
import squeal

from conftest import run_cli


def test_loci_are_those_of_squeal_loci(tmp_path, squeal_bin):
    run_cli(squeal_bin, "loci", "--case", 3, "--points", 300, "--out", tmp_path)
    l = squeal.loci(case=3, points=300)
    with open(tmp_path / "loci.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert l.eigenvalues.dtype == np.complex128
    assert l.eigenvalues.shape == (len(l.frequency_hz), 6)  # 3 per contact, two contacts
    index = {float(v): k for k, v in enumerate(l.frequency_hz)}
    assert len(index) == len({r["frequency_hz"] for r in rows})
    for r in rows:
        value = l.eigenvalues[index[float(r["frequency_hz"])], int(r["locus"])]
        assert value == complex(float(r["re"]), float(r["im"])), r
    meta = json.loads((tmp_path / "loci.json").read_text())
    assert l.case == meta["case"] == 3 and list(l.band_hz) == meta["frequency_hz"]
    assert len(l.crossings) == len(meta["crossings"])
    for got, want in zip(l.crossings, meta["crossings"]):
        assert got["frequency_hz"] == want["frequency_hz"]
        assert got["re_lambda"] == want["re_lambda"] and got["sense"] == want["sense"]


@pytest.mark.parametrize(
    "kwargs, path",
    [({"min_hz": 50.0}, "min_hz"), ({"max_hz": 1e5}, "max_hz"), ({"points": 1}, "points"),
     ({"case": -1}, "case")],
)
def test_loci_arguments_are_range_checked(kwargs, path):
    with pytest.raises(squeal.ScenarioError) as e:
        squeal.loci(**kwargs)
    assert e.value.path == path and e.value.allowed is not None
