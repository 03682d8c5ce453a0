"""Reading a user's text file, with the errors a user should see."""

from __future__ import annotations

from pathlib import Path

from .errors import FormatError

#: Engine and scenario files are small; anything larger is refused before it is read.
MAX_BYTES = 16 * 1024 * 1024


def read_text(path, error=FormatError) -> str:
    """The file's text (UTF-8), or ``error`` (a FormatError class) naming the file."""
    path = Path(path)
    try:
        size = path.stat().st_size
    except OSError as err:
        raise error(path, None, err.strerror or "cannot be read") from None
    if size > MAX_BYTES:
        raise error(path, None, f"file is {size / 2**20:.0f} MiB, more than this reader takes")
    try:
        return path.read_bytes().decode("utf-8")
    except UnicodeDecodeError:
        raise error(path, None, "not a text file (UTF-8)") from None


def confined(spec: str, folder: Path | None, where, field: str) -> Path | None:
    """The file (or folder) that ``spec``, named in the file ``where`` at ``folder``,
    stands for: relative to ``folder``, else to the working folder, and inside it once
    symlinks are followed; None where neither holds it (a built-in name, or a file that
    does not exist, which the reader then reports). An absolute path, or one that leads
    out of both folders, is a :class:`FormatError` naming ``field``: a file names only
    files beside it or below it (docs/scenarios.md)."""
    path = Path(spec)
    if path.is_absolute() or path.drive:
        raise FormatError(where, None, f"{field}: an absolute path; name a file relative to "
                          "this one (beside it or below it) or to the working folder")  # fmt: skip
    roots = dict.fromkeys(r.resolve() for r in (folder, Path.cwd()) if r is not None)
    outside = ".." in path.parts
    for root in roots:
        target = (root / path).resolve()
        if target == root or root in target.parents:
            if target.exists():
                return target
        elif (root / path).exists():
            outside = True
    if outside:
        raise FormatError(where, None, f"{field}: {spec!r} leads outside this file's folder "
                          "and the working folder (a file names files beside it or below "
                          "it, or below the folder fuzzyacc runs in)")  # fmt: skip
    return None
