"""fuzzyacc: design, simulate and evaluate fuzzy-PID adaptive cruise control.

The common path (imported when first used, so ``import fuzzyacc`` stays light):

- :func:`load_scenario` (a built-in name or a file), or
  :meth:`Scenario.from_dict <fuzzyacc.scenario.scenario.Scenario.from_dict>`;
- :func:`simulate` (a batch of scenarios, one DataFrame, SI units);
- :func:`score` (every figure of one scenario's run) and :func:`plot` (its figure).
"""

from . import _numba  # noqa: F401  (before any kernel is compiled: sets the cache folder)

__version__ = "0.1.0"

_LAZY = {
    "load_scenario": "api",
    "score": "api",
    "plot": "api",
    "simulate": "sim.closed_loop",
    "Scenario": "scenario.scenario",
}
__all__ = ["__version__", *_LAZY]


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'fuzzyacc' has no attribute {name!r}")


def __dir__():
    return sorted([*globals(), *_LAZY])
