"""fuzzyacc: design, simulate and evaluate fuzzy-PID adaptive cruise control."""

from . import _numba  # noqa: F401  (before any kernel is compiled: sets the cache folder)

__version__ = "0.1.0"
