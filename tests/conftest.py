"""Shared fixtures: the peer environment (.venv-peers) and Debian's fuzzylite tool."""

from __future__ import annotations

import json
import os
import shutil
import signal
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


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture
def interruptible():
    """``preexec_fn`` for a child that a test interrupts with SIGINT: a shell's
    background job inherits SIGINT ignored, and a Python started so never sees it."""
    return _default_sigint


EXCERPT_S = 120.0  # s of platoon 7 the trace tests cut out
VEHICLE_ORDER = "Audi(A8),Tesla(Model3),BMW(X5),Audi(A6),Mercedes(A class)"


def write_pair_excerpts(folder: Path, seconds: float = EXCERPT_S) -> list[Path]:
    """The first ``seconds`` of the bundled platoon-7 pair files, as plain pair CSVs."""
    import pandas as pd

    from fuzzyacc.scenario.recorded import _platoons

    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for src in _platoons()["platoon7"]:
        frame = pd.read_csv(src)
        target = folder / src.name.removesuffix(".gz")
        frame[frame["t"] - frame["t"].iloc[0] <= seconds].to_csv(target, index=False)
        out.append(target)
    return out


def write_raw_openacc(path: Path, seconds: float = EXCERPT_S) -> Path:
    """Platoon 7's first ``seconds`` in JRC's raw layout (five metadata lines, then
    Time, per car Speed/Lat/Lon/E/N/U, per follower IVS), rebuilt from the pair files."""
    import numpy as np

    from fuzzyacc.scenario.recorded import resolve_platoon

    tr = resolve_platoon("platoon7")
    keep = tr.t <= seconds
    n = tr.speeds.shape[0]
    names = ["Time"]
    cols = [tr.t[keep] + 1.0]
    for k in range(n):
        x = np.cumsum(np.r_[0.0, 0.05 * (tr.speeds[k][1:] + tr.speeds[k][:-1])])[keep]
        names += [
            f"Speed{k + 1}",
            f"Lat{k + 1}",
            f"Lon{k + 1}",
            f"E{k + 1}",
            f"N{k + 1}",
            f"U{k + 1}",
        ]
        cols += [tr.speeds[k][keep], np.full(x.size, 57.78), np.full(x.size, 12.77), x,
                 np.zeros(x.size), np.zeros(x.size)]  # fmt: skip
    for k in range(n - 1):
        names.append(f"IVS{k + 1}")
        cols.append(tr.gaps[k][keep])
    meta = [f"Vehicle order,{VEHICLE_ORDER}", "Driver,Human,ACC,ACC,ACC,ACC",
            "ACC,off,on,on,on,on", "Distance setting,-,min,min,min,min",
            "Date,04/07/2019"]  # fmt: skip
    rows = [",".join(f"{v:.4f}" for v in r) for r in np.column_stack(cols)]
    path.write_text("\n".join([*meta, ",".join(names), *rows]) + "\n", encoding="utf-8")
    return path


@pytest.fixture
def pair_excerpts(tmp_path) -> list[Path]:
    """Platoon 7's first EXCERPT_S seconds as four pair files in ``tmp_path/platoon7``."""
    return write_pair_excerpts(tmp_path / "platoon7")


@pytest.fixture
def raw_openacc(tmp_path) -> Path:
    """Platoon 7's first EXCERPT_S seconds as a raw OpenACC file."""
    return write_raw_openacc(tmp_path / "ASta_040719_platoon7.csv")
