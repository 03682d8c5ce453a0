"""A new user's first minutes: `make run` on a fresh clone with an empty compile cache
(the install included), and the first and second `fuzzyacc run paper` from an installed
wheel; the core install's package count.

The goals (issue: the first ten minutes) stand beside our figures as the peer: `make
run` under 240 s, the first run from a wheel under 45 s. pip's download cache is used
as on any machine that installed Python packages before; the compile cache is empty.

    .venv/bin/python bench/first_run.py [--skip-make]

Ends with one JSON line: ``make_run_s``, ``first_run_s``, ``warm_run_s``,
``core_packages``, ``says_compiling``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOALS = {"make_run_s": 240.0, "first_run_s": 45.0}
PYTHON = os.environ.get("PYTHON") or "python3.11"


def _timed(command, cwd, env) -> tuple[float, subprocess.CompletedProcess]:
    start = time.perf_counter()
    proc = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True,
                          check=False)  # fmt: skip
    elapsed = time.perf_counter() - start
    if proc.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed:\n{proc.stdout}\n{proc.stderr}")
    return elapsed, proc


def _env(cache: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("VIRTUAL_ENV", "NUMBA_"))}
    env["NUMBA_CACHE_DIR"] = str(cache)
    return env


def make_run(work: Path) -> float:
    clone = work / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    seconds, _ = _timed(["make", "run", f"PYTHON={PYTHON}"], clone, _env(work / "cache-make"))
    return seconds


def wheel_runs(work: Path) -> tuple[float, float, int, bool]:
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w",
                    str(work / "wheel"), str(ROOT)], check=True)  # fmt: skip
    wheel = next((work / "wheel").glob("fuzzyacc-*.whl"))
    venv = work / "venv"
    subprocess.run([PYTHON, "-m", "venv", str(venv)], check=True)
    subprocess.run([venv / "bin/python", "-m", "pip", "install", "-q", str(wheel)], check=True)
    listed = subprocess.run([venv / "bin/python", "-m", "pip", "list", "--format", "json"],
                            capture_output=True, text=True, check=True)  # fmt: skip
    packages = [p["name"] for p in json.loads(listed.stdout)]
    core = len([p for p in packages if p not in ("pip", "setuptools", "wheel", "fuzzyacc")])
    env = _env(work / "cache-wheel")
    command = [venv / "bin/fuzzyacc", "run", "paper", "--out", str(work / "out")]
    first, proc = _timed(command, work, env)
    warm, _ = _timed(command, work, env)
    return first, warm, core, "compiling the simulation kernels" in proc.stderr


def _line(what: str, seconds: float, key: str) -> None:
    goal = GOALS[key]
    print(f"{what:<44} {seconds:7.1f} s (goal {goal:.0f} s: {seconds / goal:.2f} of it)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-make", action="store_true", help="only the wheel's runs")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="fuzzyacc-first-run-") as tmp:
        work = Path(tmp)
        make_s = None if args.skip_make else make_run(work)
        first, warm, core, said = wheel_runs(work)
    if make_s is not None:
        _line("make run, fresh clone, empty compile cache", make_s, "make_run_s")
    _line("first run paper from a wheel", first, "first_run_s")
    print(f"{'second run paper':<44} {warm:7.1f} s")
    print(f"core install: {core} packages beyond pip, setuptools and fuzzyacc; "
          f"says it compiles: {said}")  # fmt: skip
    print(json.dumps({"make_run_s": make_s, "first_run_s": first, "warm_run_s": warm,
                      "core_packages": core, "says_compiling": said}))  # fmt: skip


if __name__ == "__main__":
    main()
