"""A sweep from Python gives the numbers and files of ``squeal sweep`` for the same
scenario and seed: ``save(dir)`` writes byte-identical files apart from the fields that
record when and how the run was made (``elapsed_s`` in summary.json; the manifest's
``command_line`` and the hash and size of summary.json it lists)."""

import csv
import json

import numpy as np
import pytest
import squeal

from conftest import SCENARIO, in_root, run_cli

CASES, SEED = 12, 5


@pytest.fixture(scope="module")
def both(tmp_path_factory, squeal_bin):
    with in_root():
        cli = tmp_path_factory.mktemp("cli")
        py = tmp_path_factory.mktemp("py")
        run_cli(squeal_bin, "sweep", SCENARIO, "--out", cli, "--cases", CASES, "--seed", SEED)
        result = squeal.sweep(squeal.Scenario(SCENARIO), cases=CASES, seed=SEED)
        result.save(py, force=True)
    return cli, py, result


def files(d):
    return sorted(str(p.relative_to(d)) for p in d.rglob("*") if p.is_file())


def without_timing(summary):
    s = dict(summary)
    s.pop("elapsed_s")
    return s


def test_save_writes_the_files_of_the_command_line(both):
    cli, py, _ = both
    assert files(cli) == files(py)
    assert {"summary.json", "unstable.csv", "cases.csv", "manifest.json"} <= set(files(py))
    assert any(n.endswith(".svg") for n in files(py)) and any(n.endswith(".png") for n in files(py))
    for name in files(cli):
        if name in ("summary.json", "manifest.json"):
            continue
        assert (cli / name).read_bytes() == (py / name).read_bytes(), name
    a = json.loads((cli / "summary.json").read_text())
    b = json.loads((py / "summary.json").read_text())
    assert without_timing(a) == without_timing(b)
    ma = json.loads((cli / "manifest.json").read_text())
    mb = json.loads((py / "manifest.json").read_text())
    for m in (ma, mb):
        m.pop("command_line")
        m["files"] = [f for f in m["files"] if f["path"] != "summary.json"]
    assert ma == mb


def test_summary_attributes_are_the_summary_file(both):
    cli, _, result = both
    summary = json.loads((cli / "summary.json").read_text())
    assert without_timing(result.summary.to_dict()) == without_timing(summary)
    # `cases` is the array of cases.csv; the count is the summary's.
    assert result.summary.cases == CASES == len(result.cases)
    assert result.cases_with_squeal == summary["cases_with_squeal"]
    assert result.seed == SEED
    first = result.occurrence_by_mode[0]
    assert first.mode_hz == summary["occurrence_by_mode"][0]["mode_hz"]
    assert first.squeal_hz_range == summary["occurrence_by_mode"][0]["squeal_hz_range"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("name", ["unstable", "cases"])
def test_arrays_hold_exactly_the_numbers_of_the_csv_files(both, name):
    cli, _, result = both
    header, rows = read_csv(cli / f"{name}.csv")
    array = getattr(result, name)
    assert list(array.dtype.names) == header
    assert len(array) == len(rows)
    for j, col in enumerate(header):
        for i, row in enumerate(rows):
            v, text = array[col][i], row[j]
            if array.dtype[col].kind == "U":
                assert v == text
            elif text == "":
                assert (np.isnan(v) if array.dtype[col].kind == "f" else v == -1), (col, i)
            else:
                assert v == (float(text) if array.dtype[col].kind == "f" else int(text)), (col, i)
