"""The worked example of docs/python.md runs as written (in a scratch folder that sees the
repository's fixtures), and its saved result set is the main job's."""

import json
import re

from conftest import ROOT


def test_the_worked_example_runs(tmp_path, monkeypatch, capsys):
    text = (ROOT / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    (tmp_path / "fixtures").symlink_to(ROOT / "fixtures")
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], "docs/python.md", "exec"), {})
    out = tmp_path / "results" / "curve18m-inner-py"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["cases"] == 450 and summary["scenario_file"] == "fixtures/curve18m/inner.json"
    assert f"{summary['cases_with_squeal']} of 450 cases may squeal" in capsys.readouterr().out
    assert (out / "manifest.json").exists()
