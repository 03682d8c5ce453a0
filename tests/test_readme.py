"""Every command and Python snippet of the README runs as written, from the checkout's
root (the files it names are shipped under ``examples/``), so the README cannot rot.

The slow commands run shortened by the flags in :data:`SHORTER` (the same command on
fewer scenarios or without its slowest part); ``FUZZYACC_README_FULL=1`` runs them as
written too.
"""

from __future__ import annotations

import os
import re
import shlex
from pathlib import Path

import pytest

from fuzzyacc.cli import main

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")

#: commands that set up an environment rather than use fuzzyacc: make's and pip's
SETUP = ("make ", "pip ")
#: a slow command -> (what it is shortened by: text replaced, its replacement)
SHORTER = {
    "fuzzyacc compare --suite standard": (
        "--suite standard",
        "--suite paper --controllers fuzzy-pid,idm",
    ),
    "fuzzyacc platoon platoon7": ("platoon7", "platoon7 --no-frequency"),
    "fuzzyacc vehicle --out out": ("--out out", "--out out --no-tracking"),
    "fuzzyacc suite paper --report out/paper.html": ("suite paper", "suite paper-fc-cutin"),
    "fuzzyacc tune examples/tune-fuzzy-pid.yaml --out out/tune-fuzzy-pid": (
        "examples/tune-fuzzy-pid.yaml",
        "examples/tune-quick.yaml",
    ),
}


def _blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, re.S)


def _shell_commands() -> list[str]:
    """The fenced shell blocks' commands (comments dropped, continued lines joined) and
    the inline ``fuzzyacc ...`` commands of the prose."""
    commands = []
    for block in _blocks("sh"):
        for line in block.replace("\\\n", " ").splitlines():
            command = line.split("  #")[0].strip()
            if command and not command.startswith(SETUP):
                commands.append(command)
    inline = re.findall(r"`(fuzzyacc [^`]+)`", re.sub(r"```.*?```", "", README, flags=re.S))
    commands += [" ".join(c.split()) for c in inline if " COMMAND" not in c]
    return list(dict.fromkeys(commands))


COMMANDS = _shell_commands()


@pytest.fixture
def checkout(tmp_path, monkeypatch):
    """A folder that looks like the checkout's root to a command: its examples."""
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_readme_has_commands_and_snippets():
    assert len(COMMANDS) >= 10 and len(_blocks("python")) >= 2
    assert all(c.startswith("fuzzyacc ") for c in COMMANDS)
    assert set(SHORTER) <= set(COMMANDS)  # a shortened command is still in the README


@pytest.mark.parametrize("command", COMMANDS)
def test_a_readme_command_runs(checkout, capsys, command):
    if command in SHORTER and not os.environ.get("FUZZYACC_README_FULL"):
        command = command.replace(*SHORTER[command])
    try:
        code = main(shlex.split(command)[1:])
    except SystemExit as stop:  # --help
        code = stop.code
    assert code == 0, capsys.readouterr().err
    for path in re.findall(r"(?:--out|--report|--json) (\S+)", command):
        assert (checkout / path).exists(), path


@pytest.mark.parametrize("number", range(len(_blocks("python"))))
def test_a_readme_snippet_runs(checkout, number):
    exec(compile(_blocks("python")[number], f"README.md python block {number}", "exec"), {})
