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
