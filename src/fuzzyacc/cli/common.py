"""What the commands share: the user's errors, the argument parser that suggests, output
checks made before any work runs, tables, JSON Lines and the progress bar."""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..atomic import atomic_path, write_text
from ..control.settings import DEFAULT_PROFILE, PROFILES
from ..errors import did_you_mean
from ..report.html import cell


class UserError(Exception):
    """A problem with the user's input: reported in one line, exit status 2."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors and the nearest valid choice for a mistyped one."""

    def _check_value(self, action, value):
        if action.choices is not None and value not in action.choices:
            choices = [str(c) for c in action.choices]
            hint = did_you_mean(value, choices)
            raise argparse.ArgumentError(
                action, f"invalid choice {value!r}{hint}; one of {', '.join(choices)}"
            )

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def unrecognized(parser: argparse.ArgumentParser, extras: list[str]) -> str:
    """The message for arguments no option takes, with the nearest option of the
    (sub)command they were given to."""
    options = [o for o in parser._option_string_actions if o.startswith("--")]
    first = extras[0]
    hint = did_you_mean(first.split("=")[0], options) if first.startswith("-") else ""
    return f"unrecognized arguments: {' '.join(extras)}{hint}"


def check_output(option: str, path, folder: bool = False) -> Path | None:
    """``path`` (from ``option``) checked before any work runs: a folder (``folder``) or
    a file whose folder can be made and written to. Nothing is created."""
    if path is None:
        return None
    path = Path(path)
    if folder and path.exists() and not path.is_dir():
        raise UserError(f"{option}: {path} is a file, not a folder")
    if not folder and path.is_dir():
        raise UserError(f"{option}: {path} is a folder, not a file")
    base = path if folder else path.parent
    while not base.exists():
        base = base.parent
    if not base.is_dir():
        raise UserError(f"{option}: cannot write {path}: {base} is not a folder")
    try:
        with tempfile.TemporaryFile(dir=base):
            pass
    except OSError as err:
        raise UserError(f"{option}: cannot write {path}: {err.strerror or err}") from None
    return path


def json_and_report(args) -> tuple[Path | None, Path | None]:
    """``--json`` and ``--report``, checked (:func:`check_output`)."""
    return check_output("--json", args.json), check_output("--report", args.report)


def trace_argument(p) -> None:
    p.add_argument("--trace", metavar="DIR", dest="trace_out",
                   help="write the time series to DIR: runs.csv, and runs.parquet where "
                   "the scale extra is installed")  # fmt: skip


def write_trace(folder: Path, frame, controller: str | None = None) -> None:
    """The run's time series (every channel at full resolution, SI units, a row per
    record step of each scenario) as ``folder/runs.csv``, and as ``runs.parquet`` where
    pyarrow (the ``scale`` extra) is installed; a ``controller`` column where the frame
    has none."""
    from ..errors import has_module

    if controller is not None and "controller" not in frame:
        frame = frame.assign(controller=controller)
    write_text(folder / "runs.csv", frame.to_csv(index=False))
    written = ["runs.csv"]
    if has_module("pyarrow"):
        with atomic_path(folder / "runs.parquet") as tmp:
            frame.to_parquet(tmp, index=False)
        written.append("runs.parquet")
    else:
        written.append("no Parquet without the scale extra: pip install 'fuzzyacc[scale]'")
    print(f"wrote the time series to {folder}/ ({'; '.join(written)})")


def save_figure(fig, path: Path, dpi: int = 110) -> None:
    """Write a matplotlib figure atomically."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi)


def text_table(frame) -> str:
    """A DataFrame as the terminal shows it: every cell through
    :func:`~fuzzyacc.report.html.cell` (None and NaN as '-')."""
    return frame.astype(object).map(cell).to_string(index=False)


def markdown(frame) -> str:
    head = "| " + " | ".join(frame.columns) + " |"
    rule = "|" + "|".join("---" for _ in frame.columns) + "|"
    rows = ["| " + " | ".join(cell(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join([head, rule, *rows]) + "\n"


def json_lines(rows) -> str:
    def clean(v):
        if isinstance(v, float) and not np.isfinite(v):
            return None
        return bool(v) if isinstance(v, np.bool_) else v

    return "".join(json.dumps({k: clean(v) for k, v in row.items()}) + "\n" for row in rows)


def progress(total_label: str, unit: str | None = None):
    """A progress callback: a rich bar in a terminal, nothing in CI or when piped;
    ``unit`` adds the rate (``unit``/s)."""
    if not sys.stderr.isatty() or os.environ.get("CI"):
        return None, None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn
    from rich.text import Text

    columns = ["[progress.description]{task.description}", BarColumn(), MofNCompleteColumn()]
    if unit is not None:

        class Rate(TimeRemainingColumn):
            def render(self, task):
                return Text(f"{task.speed:,.0f} {unit}/s" if task.speed else f"- {unit}/s")

        columns.append(Rate())
    bar = Progress(*columns, TimeRemainingColumn(), transient=True)
    task = bar.add_task(total_label, total=None)
    bar.start()
    return bar, lambda done, total: bar.update(task, completed=done, total=total)


@contextmanager
def showing_progress(total_label: str, unit: str | None = None):
    """:func:`progress`'s callback (None where no bar is shown) for a ``with`` block; the
    bar goes when the block ends, however it ends."""
    bar, update = progress(total_label, unit)
    try:
        yield update
    finally:
        if bar is not None:
            bar.stop()


def profile_argument(p) -> None:
    p.add_argument("--profile", default=DEFAULT_PROFILE, choices=PROFILES,
                   help=f"saturation profile (default: {DEFAULT_PROFILE}; a scenario's own "
                   "comes first)")  # fmt: skip


def settings_argument(p) -> None:
    p.add_argument("--settings", help="controller settings file merged over the shipped ones")


def controller_arguments(p) -> None:
    """--profile, --controller (every registered one) and --settings."""
    from ..control.registry import names

    profile_argument(p)
    p.add_argument("--controller", default="fuzzy-pid", choices=names(),
                   help="fuzzy-pid (default), the fixed-gain pid baseline, or a peer "
                   "(fuzzyacc list controllers)")  # fmt: skip
    settings_argument(p)


def seed(value: int | None) -> int | None:
    if value is not None and value < 0:
        raise UserError(f"--seed: must be >= 0, got {value}")
    return value
