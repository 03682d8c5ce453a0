"""The Python examples of the docs run as written (a user can do all the CLI does)."""

from __future__ import annotations

import re
from pathlib import Path

DOCS = Path(__file__).resolve().parent.parent / "docs"


def _python_block(page: str, heading: str) -> str:
    text = (DOCS / page).read_text()
    section = text.split(f"## {heading}\n", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_suite_page_python_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(_python_block("suite.md", "Python"), "docs/suite.md", "exec"), namespace)
    assert (tmp_path / "approach.png").stat().st_size > 10_000
    assert len(namespace["rows"]) == 3 and len(namespace["frame"]) > 100
    assert "approach-slower-100-to-60 True" in capsys.readouterr().out


def test_the_traffic_page_python_runs():
    namespace: dict = {}
    exec(compile(_python_block("traffic.md", "Python"), "docs/traffic.md", "exec"), namespace)
    assert len(namespace["p"]["ours"]["l2_ratio"]) == 3


def test_the_peers_page_python_runs(capsys):
    namespace: dict = {}
    exec(compile(_python_block("peers.md", "Python"), "docs/peers.md", "exec"), namespace)
    assert len(namespace["table"]) == 4 * 3
    assert "step_cost_us" in capsys.readouterr().out


def test_the_peers_page_own_controller_runs():
    from fuzzyacc.control.registry import names, unregister
    from fuzzyacc.scenario.library import resolve
    from fuzzyacc.sim.closed_loop import simulate

    code = _python_block("peers.md", "A controller of your own")
    try:
        exec(compile(code, "docs/peers.md", "exec"), {})
        assert "constant-gap" in names()
        frame = simulate([s for s, _ in resolve("paper-fc-follow")], controller="constant-gap")
        following = frame["mode"] == "FC"
        assert following.mean() > 0.9 and frame["gap"].min() > 5.0
        assert (frame.loc[following, "d_safe"] == 20.0).all()
    finally:
        unregister("constant-gap")


def test_the_sweeps_page_python_runs(tmp_path, monkeypatch, capsys):
    root = DOCS.parent
    (tmp_path / "examples").mkdir()
    text = (root / "examples" / "sweep-lead-brake.yaml").read_text()
    (tmp_path / "examples" / "sweep-lead-brake.yaml").write_text(
        text.replace("samples: 200", "samples: 6").replace("batch: 100", "batch: 3"))  # fmt: skip
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(_python_block("sweeps.md", "Python"), "docs/sweeps.md", "exec"), namespace)
    assert len(namespace["table"]) == 6 and (tmp_path / "out" / "lead-brake.parquet").is_file()
    assert "collisions_within_authority" in capsys.readouterr().out
