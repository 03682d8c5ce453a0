"""Errors shared by every layer."""

from __future__ import annotations


class FuzzyaccError(ValueError):
    """Something the user supplied (a value, a file) that fuzzyacc cannot use as given."""


class FormatError(FuzzyaccError):
    """A file that cannot be read: names the file, the line or field, and what is wrong."""

    def __init__(self, path, line: int | None, message: str):
        self.path = str(path)
        self.line = line
        self.message = message
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")
