"""Controller groups: rows with other settings side by side in one compiled call give
the records each settings gives alone, to the bit (a tuner's candidates in one batch)."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.settings import settings_from_mapping
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import PARALLEL_FROM, run_arrays

SCENARIOS = ("paper-fc-cutin", "lead-brake-3.5ms2", "cut-in-short-slower")


@pytest.fixture(scope="module")
def scenarios():
    return [s for name in SCENARIOS for s, _ in resolve(name)]


def _settings():
    soft = settings_from_mapping({"following": {"base_gains": [0.05, 0.001, 0.2]},
                                  "floor_jerk": 2.0}, "soft")  # fmt: skip
    firm = settings_from_mapping({"following": {"base_gains": [0.15, 0.003, 0.5]},
                                  "safe_distance": {"constant-time-gap": {"time_gap": 1.8}}},
                                 "firm")  # fmt: skip
    return soft, firm


def test_groups_give_each_settings_own_records(scenarios):
    soft, firm = _settings()
    _, alone_soft = run_arrays(scenarios, profile="iso15622", settings=soft)
    _, alone_firm = run_arrays(scenarios, profile="iso15622", settings=firm)
    per_row = [soft] * len(scenarios) + [firm] * len(scenarios)
    _, together = run_arrays(scenarios * 2, profile="iso15622", settings=per_row)
    b = len(scenarios)
    assert np.array_equal(together[:b], alone_soft, equal_nan=True)
    assert np.array_equal(together[b:], alone_firm, equal_nan=True)
    assert not np.array_equal(alone_soft, alone_firm, equal_nan=True)  # the groups differ


def test_groups_on_the_threads_cut_chunks_at_their_bounds(scenarios):
    """A batch large enough for the threads, in many groups of unequal size."""
    soft, firm = _settings()
    rows = scenarios * 30  # 90 rows: above PARALLEL_FROM
    assert len(rows) >= PARALLEL_FROM
    per_row = [soft] * 41 + [firm] * 49
    _, together = run_arrays(rows, profile="iso15622", settings=per_row)
    _, alone_soft = run_arrays(rows[:41], profile="iso15622", settings=soft)
    _, alone_firm = run_arrays(rows[41:], profile="iso15622", settings=firm)
    assert np.array_equal(together[:41], alone_soft, equal_nan=True)
    assert np.array_equal(together[41:], alone_firm, equal_nan=True)


def test_settings_per_row_must_match_the_batch(scenarios):
    soft, _ = _settings()
    with pytest.raises(ValueError, match="one per scenario"):
        run_arrays(scenarios, settings=[soft])


def test_candidates_with_moved_partitions_run_as_groups(scenarios):
    """Engines of one structure with other breakpoints: each group as alone; the
    shipped widths give the shipped records."""
    from fuzzyacc.control.settings import shipped_settings

    ones = settings_from_mapping({"following": {"partitions": {"E2": [1.0] * 6}}}, "ones")
    moved = settings_from_mapping({"following": {"partitions": {"E2": [2, 1, 1, 1, 1, 2],
                                                                "Vr": [1, 2, 1, 1, 2, 1]}}},
                                  "moved")  # fmt: skip
    _, shipped = run_arrays(scenarios, profile="iso15622", settings=shipped_settings())
    _, alone = run_arrays(scenarios, profile="iso15622", settings=moved)
    b = len(scenarios)
    _, together = run_arrays(scenarios * 2, profile="iso15622", settings=[ones] * b + [moved] * b)
    assert np.array_equal(together[:b], shipped, equal_nan=True)
    assert np.array_equal(together[b:], alone, equal_nan=True)
    assert not np.array_equal(alone, shipped, equal_nan=True)
