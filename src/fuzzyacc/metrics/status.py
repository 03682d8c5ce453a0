"""A scored run's status in words, worst first: what a report marks and sorts by.

The marks, from a row of :func:`fuzzyacc.metrics.suite.score`:

- ``collision``: the gap reached zero (within ACC's authority, a failure; beyond it, a
  failure too unless a takeover request came first, as ``safety_pass`` says);
- ``takeover request``: the ACC asked the driver to take over;
- ``ISO violation``: an ISO 15622 check failed;
- ``time gap under 0.8 s``: some time was spent under ISO 15622's least time gap (not
  marked beside a collision, which implies it).

A run with none of them is ``pass``.
"""

from __future__ import annotations

from .batch import SHORT_TIME_GAP

#: the marks, worst first
MARKS = ("collision", "takeover request", "ISO violation",
         f"time gap under {SHORT_TIME_GAP:g} s")  # fmt: skip


def marks(row: dict) -> list[str]:
    """The marks of one scored run, worst first (empty: it passed clean)."""
    hit = row.get("collision_s") is not None or bool(row.get("collision"))
    found = {
        MARKS[0]: hit,
        MARKS[1]: row.get("takeover_request_s") is not None,
        MARKS[2]: row.get("iso_pass") is False,
        MARKS[3]: not hit and (row.get("time_gap_below_s") or 0.0) > 0.0,  # implied by a hit
    }
    return [m for m in MARKS if found[m]]


def status(row: dict) -> str:
    """The marks as one phrase (``"collision, takeover request"``), ``"pass"`` if none;
    a scenario built beyond ACC's authority says so."""
    text = ", ".join(marks(row)) or "pass"
    return f"{text} (beyond authority)" if row.get("beyond_authority") else text


def severity(row: dict) -> str:
    """``"fail"`` (the safety check failed), ``"warn"`` (a mark, but safe) or ``"pass"``."""
    if row.get("safety_pass") is False:
        return "fail"
    return "warn" if marks(row) else "pass"


def rank(row: dict) -> tuple:
    """Sort key, worst first: failures, then by the worst mark, then clean runs."""
    found = marks(row)
    order = {"fail": 0, "warn": 1, "pass": 2}[severity(row)]
    return (order, MARKS.index(found[0]) if found else len(MARKS))
