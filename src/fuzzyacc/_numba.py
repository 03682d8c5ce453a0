"""Where numba caches fuzzyacc's compiled kernels.

numba keys a cached function on its own file only, not on the files of the functions it
calls, so a kernel calling into another module could load stale machine code after that
module changed. The cache therefore lives in a folder named after a hash of the source
of every module with a kernel (one that imports numba) and of every package module
those import, directly or not: a change to any of them starts a fresh cache, while a
change to the rest (the command line, the metrics, the reports) keeps the compiled
kernels.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
from pathlib import Path

import numba

_RELATIVE = re.compile(r"^\s*from (\.+)([\w.]*) import (.+)$", re.M)
_NUMBA = re.compile(r"^\s*(import numba|from numba)\b", re.M)


def _imports(path: Path, root: Path) -> set[Path]:
    """The package's modules that ``path`` imports relatively (``from .x import y``,
    ``from .. import z``: a name may be a module too)."""
    out = set()
    text = path.read_text(encoding="utf-8")
    for dots, module, names in _RELATIVE.findall(text):
        base = path.parent
        for _ in range(len(dots) - 1):
            base = base.parent
        target = base.joinpath(*module.split(".")) if module else base
        names = names.strip("() \\").replace("\n", " ")
        candidates = [target.with_suffix(".py"), target / "__init__.py"]
        candidates += [target / f"{n.strip().split(' ')[0]}.py" for n in names.split(",")]
        out |= {c.resolve() for c in candidates if c.is_file() and root in c.resolve().parents}
    return out


def kernel_sources(root: Path) -> list[Path]:
    """The modules with kernels (importing numba) and all package modules they import."""
    todo = [p.resolve() for p in root.rglob("*.py") if _NUMBA.search(p.read_text("utf-8"))]
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path not in seen:
            seen.add(path)
            todo.extend(_imports(path, root.resolve()) - seen)
    return sorted(seen)


def _source_hash(root: Path | None = None) -> str:
    root = (root or Path(__file__).parent).resolve()
    digest = hashlib.sha256()
    for path in kernel_sources(root):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _cache_dir() -> Path:
    base = os.environ.get("NUMBA_CACHE_DIR") or os.environ.get("XDG_CACHE_HOME")
    base = Path(base) if base else Path.home() / ".cache"
    return base / "fuzzyacc-numba" / _source_hash()


def configure() -> None:
    target = _cache_dir()
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError:
        target = Path(tempfile.gettempdir()) / "fuzzyacc-numba" / _source_hash()
        target.mkdir(parents=True, exist_ok=True)
    numba.config.CACHE_DIR = str(target)


configure()
