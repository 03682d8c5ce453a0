"""The paper's four simulation tests and its reported figures.

The tests are files of the scenario library (``data/scenarios/paper-*.yaml``), each
documenting the set-up choices the paper leaves open; the paper's figures are their
``reference`` sections. Figure keys are those of :func:`fuzzyacc.metrics.run_metrics`,
plus ``lead_lag_s`` (how long after the lead the host comes within 1 km/h of the lead's
top speed).
"""

from __future__ import annotations

from .files import load_builtin

PAPER_NAMES = ("paper-cc-accel", "paper-cc-decel", "paper-fc-follow", "paper-fc-cutin")

_LOADED = {name: load_builtin(name) for name in PAPER_NAMES}
PAPER = {name: scenario for name, (scenario, _) in _LOADED.items()}
REPORTED = {name: dict(ref.figures) for name, (_, ref) in _LOADED.items()}
