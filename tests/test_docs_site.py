"""The documentation site builds with no warning, its API reference included."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_the_site_builds_with_no_warning(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir",
                           str(tmp_path / "site")], cwd=ROOT, capture_output=True, text=True,
                          check=False)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "WARNING" not in proc.stderr
    api = (tmp_path / "site" / "api" / "index.html").read_text(encoding="utf-8")
    for name in ("load_scenario", "from_dict", "simulate", "score", "run_suite", "Engine"):
        assert f"{name}" in api
    assert "One scenario, by built-in name or file." in api  # a docstring, not only a name
    assert (
        ":class:" not in api.split('id="fuzzyacc.scenario.library.resolve"')[0]
    )  # the common path: no raw Sphinx roles
