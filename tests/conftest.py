"""Shared fixtures: the peer environment (.venv-peers) and Debian's fuzzylite tool."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PEER_SCRIPTS = Path(__file__).resolve().parent / "peers"


def _peers_python() -> str | None:
    exe = os.environ.get("FUZZYACC_PEERS_PYTHON") or str(ROOT / ".venv-peers" / "bin" / "python")
    return exe if Path(exe).is_file() else None


@pytest.fixture(scope="session")
def peers():
    """Run a script of tests/peers/ in the peer environment: ``peers(script, *args, stdin=obj)``.

    The peer libraries (pyfuzzylite, scikit-fuzzy, simpful) need numpy < 2 and live in
    ``.venv-peers``, which ``make test`` builds. JSON goes in on stdin and comes back.
    """
    exe = _peers_python()
    if exe is None:
        pytest.skip("peer environment .venv-peers missing: run `make peers` (make test does)")

    def run(script: str, *args: str, stdin=None):
        proc = subprocess.run(
            [exe, str(PEER_SCRIPTS / script), *args],
            input=json.dumps(stdin) if stdin is not None else None,
            capture_output=True,
            text=True,
            check=False,
        )
        if proc.returncode != 0:
            raise AssertionError(f"{script} failed:\n{proc.stderr}")
        return json.loads(proc.stdout)

    return run


@pytest.fixture(scope="session")
def fuzzylite_examples(peers) -> Path:
    """pyfuzzylite's bundled examples (.fll engines with .fld tables)."""
    return Path(peers("fuzzylite_eval.py", "examples"))


@pytest.fixture(scope="session")
def fuzzylite_tool() -> str:
    """Debian's ``fuzzylite`` command (C++ library 6.0)."""
    exe = shutil.which("fuzzylite")
    if exe is None:
        pytest.skip("Debian's fuzzylite tool is missing (make test installs it as root)")
    return exe


@pytest.fixture
def python_exe() -> str:
    return sys.executable
