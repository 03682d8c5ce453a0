"""Files written whole or not at all: every file fuzzyacc writes goes through here.

A file is written to a temporary beside it and renamed onto its name when the writing
is done, so a reader, a crash or a full disk never leaves half a file under the name:
the temporary is removed if the writing fails. The temporary is created exclusively
(it did not exist, so no file or symlink planted under its name is followed) with the
permissions of an ordinary new file (the process's umask applies).
"""

from __future__ import annotations

import os
import secrets
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from .errors import FuzzyaccError


def _fresh(path: Path) -> Path:
    """A new empty file beside ``path``, its name ending as ``path``'s (a writer that
    chooses the format by the suffix, as matplotlib does, sees the real one)."""
    while True:
        tmp = path.with_name(f".{path.stem}.{secrets.token_hex(4)}.tmp{path.suffix}")
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
        except FileExistsError:
            continue
        return tmp


@contextmanager
def atomic_path(path) -> Iterator[Path]:
    """A temporary path to write ``path``'s content to; renamed onto ``path`` when the
    block ends, removed if it raises. The folder is made where missing."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _fresh(path)
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as err:  # a full disk, a file-size limit: say which file
        tmp.unlink(missing_ok=True)
        if err.errno is None or err.filename not in (None, tmp, str(tmp)):
            raise
        # a writer's error names no file (pyarrow's) or names the temporary
        raise OSError(err.errno, os.strerror(err.errno), str(path)) from err
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_text(path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path``, whole or not at all."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_parquet(frame, path) -> None:
    """Write a pandas DataFrame to ``path`` as Parquet, whole or not at all."""
    with atomic_path(path) as tmp:
        frame.to_parquet(tmp, index=False)


class Busy(FuzzyaccError):
    """An output another fuzzyacc process is writing."""


@contextmanager
def output_lock(path) -> Iterator[None]:
    """Hold ``path``'s lock (``NAME.lock`` beside it) for the block: a second sweep or
    tune onto the same output would delete or overwrite the first's parts. The lock
    is the operating system's (``flock``): it goes with the process that held it, so a
    killed run blocks no one after it (its file is left, and taken over). Where there
    is no ``flock`` (not POSIX), no lock."""
    try:
        import fcntl
    except ImportError:
        yield
        return
    path = Path(path)
    lock = path.with_name(path.name + ".lock")
    lock.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(lock, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise Busy(f"{path}: another fuzzyacc run is writing it; wait for it to end "
                       "or write elsewhere") from None  # fmt: skip
        try:
            yield
        finally:
            lock.unlink(missing_ok=True)  # still held: no other run took it meanwhile
    finally:
        os.close(fd)
