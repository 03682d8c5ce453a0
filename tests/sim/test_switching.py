"""CC/FC switches never make the command jump: at most 2.5 m/s³ times the control step."""

import numpy as np
import pytest

from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.scenario.scenario import Scenario
from fuzzyacc.sim.closed_loop import simulate
from fuzzyacc.units import kmh_to_ms

DT = 0.02
JUMP = 2.5 * DT


def kmh(*v):
    return [float(x) for x in kmh_to_ms(v)]


SWITCHES = [
    PAPER["paper-fc-cutin"],  # CC -> FC, a car cuts in
    Scenario("cut-out", 40.0, *kmh(80, 100), [0.0], kmh(80), 40.0, 0.0, 15.0),  # FC -> CC
    # approaching a slower car from beyond the radar's range (CC -> FC at 150 m)
    Scenario("approach", 40.0, *kmh(100, 100), [0.0], kmh(60), 200.0, 0.0),
    # a faster lead drives out of range (FC -> CC at 150 m)
    Scenario("leaves-range", 60.0, *kmh(80, 90), [0.0, 5.0, 15.0], kmh(80, 80, 130), 40.0, 0.0),
    # a slower car cuts in close while the host accelerates to its set speed
    Scenario("cut-in-accelerating", 30.0, *kmh(60, 110), [0.0], kmh(70), 25.0, 4.0),
]


@pytest.mark.parametrize("profile", ["paper", "iso15622"])
def test_no_jump_at_any_switch(profile):
    runs = simulate(SWITCHES, profile=profile)
    counted = 0
    for name, run in runs.groupby("scenario"):
        mode = run["mode"].to_numpy()
        a = run.a_des.to_numpy()
        at = np.nonzero(mode[1:] != mode[:-1])[0]
        assert at.size, f"{name}: no switch happened"
        steps = np.abs(a[at + 1] - a[at])
        assert steps.max() <= JUMP + 1e-12, (name, steps.max())
        counted += at.size
        assert np.nanmin(run.gap) > 0, name
        # behind a faster lead the set speed holds: never passed by more than 1 km/h
        v_set = next(sc.set_speed for sc in SWITCHES if sc.name == name)
        assert run.speed.max() <= max(v_set, run.speed.iloc[0]) + 1 / 3.6, name
    assert counted >= len(SWITCHES)
