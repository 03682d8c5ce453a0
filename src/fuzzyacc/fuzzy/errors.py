"""Errors of the fuzzy layer."""

from __future__ import annotations

from ..errors import FormatError as _FormatError
from ..errors import FuzzyaccError


class FuzzyError(FuzzyaccError):
    """An engine, term or rule that cannot be built or evaluated as given."""


class FormatError(_FormatError, FuzzyError):
    """An engine file that cannot be read (names the file, the line and what is wrong)."""
