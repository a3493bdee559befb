"""Shared fixtures of the squeal Python suite: the repository root and the command line
binary the package's results are compared with (``SQUEAL_BIN``, default
``target/release/squeal``, which ``cargo xtask test`` builds first)."""

import contextlib
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIO = "fixtures/curve18m/inner.json"


@pytest.fixture
def root(monkeypatch):
    """Runs the test in the repository root, where the scenario paths are relative to."""
    monkeypatch.chdir(ROOT)
    return ROOT


@pytest.fixture(scope="session")
def squeal_bin():
    path = pathlib.Path(os.environ.get("SQUEAL_BIN", ROOT / "target" / "release" / "squeal"))
    if not path.exists():
        pytest.fail(f"{path} not found: build it with cargo build --release -p squeal-cli")
    return path


def run_cli(squeal_bin, *args):
    out = subprocess.run([str(squeal_bin), *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out


@contextlib.contextmanager
def in_root():
    """The repository root as the current folder (for module-scoped fixtures, which cannot
    use ``root``), the previous one restored after."""
    here = os.getcwd()
    os.chdir(ROOT)
    try:
        yield ROOT
    finally:
        os.chdir(here)
