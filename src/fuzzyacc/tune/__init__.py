"""Tuning: a controller's settings searched against scenarios, a whole generation of
candidates in one batch of the compiled loop (``fuzzyacc tune``).

:func:`run_tune` reads a tune file (:mod:`.spec`), runs it into a folder
(:mod:`.study`) and writes what it found (:func:`save`): ``candidates.parquet``,
``checkpoint.json``, ``best-settings.yaml`` (for ``--settings``), ``scenarios.csv``
(the start's and the best's figures per scenario, training and validation) and
``summary.json``.
"""

from __future__ import annotations

from ..atomic import output_lock
from .save import save
from .spec import CONSTRAINTS, OBJECTIVES, load_tune
from .study import Study, TuneError, Tuner


def run_tune(path, out, resume: bool = False, progress=None) -> Study:
    """Run the tune file ``path`` into the folder ``out`` (``resume``: go on from its
    checkpoint); returns the :class:`Study` and writes its files."""
    tune = load_tune(path)
    with output_lock(out):
        study = Tuner(tune, out, progress).run(resume)
        save(study, tune, out)
    return study


__all__ = [
    "CONSTRAINTS",
    "OBJECTIVES",
    "Study",
    "TuneError",
    "Tuner",
    "load_tune",
    "run_tune",
    "save",
]
