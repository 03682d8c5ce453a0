"""The paper's four tests: our figures beside the paper's, and the fuzzy PID against the
fixed-gain PID with its base gains (the paper's claim), both with the paper's structure
(the ``paper`` settings preset); the shipped defaults on the same tests."""

import numpy as np
import pytest

from fuzzyacc.control.settings import load_settings
from fuzzyacc.metrics.compare import fuzzy_vs_pid
from fuzzyacc.metrics.reference import reference_table
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import simulate

#: Figures ours misses, each explained in README.md and docs/control.md. The test fails
#: if another one misses (a regression) or one of these starts to land (update the docs).
KNOWN_MISSES = {
    ("paper-cc-accel", "min_accel"),  # the dip after arriving: -0.07 against -0.1
    ("paper-cc-decel", "max_accel"),  # the rise after arriving: +0.08 against +0.15
    ("paper-fc-follow", "max_accel"),  # the paper's 1.786 m/s^2, behind a lead at 0.56
    ("paper-fc-cutin", "max_accel"),  # +0.20 against +0.31
    ("paper-fc-cutin", "min_accel"),  # -0.83 against -0.5
}


@pytest.fixture(scope="module")
def cases():
    return resolve("paper")


@pytest.fixture(scope="module")
def paper():
    return load_settings("paper")


@pytest.fixture(scope="module")
def runs(cases, paper):
    return simulate([s for s, _ in cases], settings=paper)


@pytest.fixture(scope="module")
def default_runs(cases):
    return simulate([s for s, _ in cases])


def test_figures_beside_the_papers(cases, runs):
    table = reference_table(runs, cases)
    print("\n" + table.to_string(index=False))
    assert len(table) == 19
    misses = {(r.scenario, r.figure) for r in table.itertuples() if not r.within}
    assert misses == KNOWN_MISSES


@pytest.mark.parametrize("which", ["runs", "default_runs"])
def test_no_collision_and_the_set_speed_never_passed_by_more_than_1_kmh(cases, which, request):
    runs = request.getfixturevalue(which)
    for scenario, _ in cases:
        run = runs[runs.scenario == scenario.name]
        assert np.nanmin(run.gap.to_numpy(), initial=np.inf) > 0, scenario.name
        v = run.speed.to_numpy()
        reached = np.nonzero(v <= scenario.set_speed + 1e-9)[0][0]  # from above or below
        assert v[reached:].max() <= scenario.set_speed + 1 / 3.6, scenario.name


def test_fuzzy_pid_beats_the_fixed_gain_pid_on_all_four(cases, paper):
    """The paper's claim: on each test the fuzzy PID settles sooner or overshoots less
    than the fixed-gain PID with its base gains, without a higher peak acceleration
    (``metrics.compare.wins``); each FC test by at least 3 % (not a rounding)."""
    table, verdict = fuzzy_vs_pid([s for s, _ in cases], settings=paper)
    print("\n" + table.to_string(index=False))
    assert all(verdict.values()), verdict
    for name in ("paper-fc-follow", "paper-fc-cutin"):
        f, p = (table[(table.scenario == name) & (table.controller == c)].iloc[0]
                for c in ("fuzzy-pid", "pid"))  # fmt: skip
        sooner = 1 - f.settling_time_s / p.settling_time_s
        assert max(sooner, 1 - f.overshoot / p.overshoot) >= 0.03, name
