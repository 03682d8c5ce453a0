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


class SimulationError(FuzzyaccError):
    """A run whose record went non-finite: it has no verdict (its inputs lie outside what
    the models hold)."""


def did_you_mean(name: str, choices) -> str:
    """`` (did you mean X?)`` for the choice nearest to ``name``, or ``""``."""
    import difflib

    near = difflib.get_close_matches(str(name), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {near[0]}?)" if near else ""


class MissingExtra(FuzzyaccError):
    """A feature whose optional dependencies are not installed: names the extra."""

    def __init__(self, feature: str, extra: str, module: str):
        super().__init__(
            f"{feature} needs {module}, which is not installed: pip install 'fuzzyacc[{extra}]'"
        )


def has_module(module: str) -> bool:
    """Whether ``module`` can be imported (found, and not blocked in ``sys.modules``)."""
    import importlib.util

    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):  # a parent missing, or blocked (None in sys.modules)
        return False


def require(module: str, extra: str, feature: str):
    """Import ``module``, or raise :class:`MissingExtra` naming the extra that has it."""
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingExtra(feature, extra, module.split(".")[0]) from None
