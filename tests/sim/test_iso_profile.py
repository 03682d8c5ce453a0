"""Under the ISO 15622 profile every paper test keeps the limits and the time gap."""

import numpy as np
import pytest

from fuzzyacc.control.saturation import load_profiles
from fuzzyacc.metrics.run import smoothed_acceleration
from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.sim.closed_loop import simulate

ISO = load_profiles()["iso15622"]


@pytest.fixture(scope="module")
def runs():
    return simulate(PAPER.values(), profile="iso15622")


def test_command_and_acceleration_within_the_iso_limits(runs):
    assert runs.a_des.between(ISO.a_min, ISO.a_max).all()
    for name, run in runs.groupby("scenario"):
        a = smoothed_acceleration(run.t.to_numpy(), run.speed.to_numpy())
        assert ISO.a_min <= a.min() and a.max() <= ISO.a_max, name


def test_jerk_of_the_command_within_the_limit(runs):
    for _, run in runs.groupby("scenario"):
        jerk = np.abs(np.diff(run.a_des.to_numpy())) / 0.02
        limit = ISO.jerk_limit(run.speed.to_numpy()[1:])
        assert (jerk <= limit + 1e-9).all()


def test_time_gap_at_least_0_8_s(runs):
    for name, run in runs.groupby("scenario"):
        seen = run[run.gap.notna() & (run.speed > 1.0)]
        if len(seen):
            assert (seen.gap / seen.speed).min() >= 0.8, name
