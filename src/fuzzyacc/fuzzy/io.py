"""Load and save engines by file type: ``.yaml``/``.yml`` (fuzzyacc), ``.fll``, ``.fis``."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from ..atomic import write_text
from ..errors import did_you_mean
from . import fis, fll, yamlio
from .engine import Engine
from .errors import FormatError


def load_engine(path, resolution: int | str | None = None) -> Engine:
    """Read an engine file; ``resolution`` applies to FLL and FIS (see their readers)."""
    path = Path(path)
    if not path.is_file():
        raise FormatError(path, None, "no such file")
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return yamlio.read(path)
    if suffix == ".fll":
        return fll.read(path, resolution=resolution)
    if suffix == ".fis":
        return fis.read(path, resolution=None if resolution == "file" else resolution)
    raise FormatError(path, None, "unknown engine file type (expected .yaml, .fll or .fis)")


def save_engine(engine: Engine, path) -> None:
    """Write an engine as ``.yaml`` or ``.fll`` by the file's suffix."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        text = yamlio.dumps(engine)
    elif suffix == ".fll":
        text = fll.dumps(engine)
    else:
        raise FormatError(path, None, "engines are saved as .yaml or .fll")
    write_text(path, text)


def builtin_engine(name: str) -> Engine:
    """One of the engines shipped with fuzzyacc (``fc-paper``, ``cc-liu``)."""
    files = resources.files("fuzzyacc") / "data" / "fuzzy"
    target = files / f"{name}.yaml"
    if not target.is_file():
        known = sorted(p.name[:-5] for p in files.iterdir() if p.name.endswith(".yaml"))
        raise FormatError(name, None, f"no built-in engine of that name{did_you_mean(name, known)} "
                          f"(known: {', '.join(known)})")  # fmt: skip
    return yamlio.loads(target.read_text(encoding="utf-8"), f"fuzzyacc:data/fuzzy/{name}.yaml")
