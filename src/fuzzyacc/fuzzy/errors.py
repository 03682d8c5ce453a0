"""Errors of the fuzzy layer."""

from __future__ import annotations


class FuzzyError(ValueError):
    """An engine, term or rule that cannot be built or evaluated as given."""


class FormatError(FuzzyError):
    """A file that cannot be read: names the file, the line and what is wrong."""

    def __init__(self, path, line: int | None, message: str):
        self.path = str(path)
        self.line = line
        self.message = message
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")
