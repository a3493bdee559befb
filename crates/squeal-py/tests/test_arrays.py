"""Shapes and dtypes of a sweep's arrays, the summary's attributes, determinism across
thread counts, and the scenario's dictionary form."""

import numpy as np
import pytest
import squeal

from conftest import SCENARIO

UNSTABLE = [
    ("case", np.int64),
    ("frequency_hz", np.float64),
    ("re_lambda", np.float64),
    ("sense", np.int8),
    ("mode_index", np.int64),
    ("mode_hz", np.float64),
    ("mode_share", np.float64),
]


@pytest.fixture(scope="module")
def result():
    return squeal.sweep(squeal.Scenario(), cases=10, seed=2, threads=2)


def test_unstable_is_one_row_per_unstable_frequency(result):
    u = result.unstable
    assert isinstance(u, np.ndarray) and u.ndim == 1
    for name, dtype in UNSTABLE:
        assert u.dtype[name] == dtype, name
    assert len(u) == len(result.summary.unstable)
    assert np.all(u["re_lambda"] > 0)
    assert set(np.unique(u["sense"])) <= {-1, 1}
    assert np.all(np.diff(u["case"]) >= 0)


def test_cases_is_one_row_per_case(result):
    c = result.cases
    assert c.shape == (10,)
    assert np.array_equal(c["case"], np.arange(10))
    assert c.dtype["unstable_frequencies"] == np.int64
    assert c.dtype["error"].kind == "U" and c.dtype["dropped_contacts"].kind == "U"
    assert c.dtype["speed_m_s"] == np.float64
    assert np.all((c["speed_m_s"] >= 1.9) & (c["speed_m_s"] <= 3.6))
    assert c["unstable_frequencies"].sum() == len(result.unstable)
    assert np.count_nonzero(c["unstable_frequencies"] > 0) == result.cases_with_squeal


def test_summary_fields_are_attributes(result):
    s = result.summary
    assert set(dir(s)) == set(s.to_dict())
    assert result.schema == s.schema and s.schema.startswith("squeal-sweep-summary/")
    assert isinstance(s.occurrence_by_mode, list)
    assert isinstance(s.occurrence_by_mode[0], squeal.Record)
    with pytest.raises(AttributeError):
        s.no_such_field


def test_results_do_not_depend_on_the_thread_count(result):
    one = squeal.sweep(squeal.Scenario(), cases=10, seed=2, threads=1)
    # Bytes: NaN fields (no closed-loop pole) compare equal too.
    assert one.unstable.tobytes() == result.unstable.tobytes()
    assert one.cases.tobytes() == result.cases.tobytes()
    other_seed = squeal.sweep(squeal.Scenario(), cases=10, seed=3, threads=1)
    assert other_seed.cases.tobytes() != result.cases.tobytes()


def test_to_dict_round_trips(root):
    s = squeal.Scenario(SCENARIO)
    d = s.to_dict()
    assert d["name"] == s.name and d["cases"] == s.cases == 450 and d["seed"] == s.seed
    again = squeal.Scenario(d, base=root / "fixtures/curve18m")
    assert again.to_dict() == d
    again.validate()
    a = squeal.sweep(s, cases=3, seed=4)
    b = squeal.sweep(again, cases=3, seed=4)
    assert a.unstable.tobytes() == b.unstable.tobytes()
    # The built-in scenario is the 18 m curve's file with its wheel inline.
    built_in = squeal.Scenario().to_dict()
    assert built_in["name"] == d["name"] and isinstance(built_in["wheel"]["modal_model"], dict)


def test_to_pandas(result):
    pd = pytest.importorskip("pandas")
    unstable, cases = result.to_pandas()
    assert isinstance(unstable, pd.DataFrame) and list(unstable.columns) == list(
        result.unstable.dtype.names
    )
    assert len(cases) == 10
