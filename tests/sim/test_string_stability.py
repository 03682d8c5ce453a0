"""String stability in simulation: platoons of 8 of our cars (the shipped defaults)
behind every bundled recorded head and behind sinusoidal heads amplify nothing: every
car-to-car L2 ratio of the spacing error is at most 1. Behind a brake pulse they do,
and the test says why."""

import numpy as np
import pytest

from fuzzyacc.control.settings import settings_from_mapping
from fuzzyacc.metrics.replay import our_string, platoon
from fuzzyacc.metrics.string import string_metrics
from fuzzyacc.scenario.recorded import bundled_pairs, resolve_platoon, resolve_traces
from fuzzyacc.scenario.scenario import Scenario
from fuzzyacc.sim.platoon import simulate_platoons

CARS = 8
SPEEDS = (10.0, 20.0, 30.0)  # m/s
FREQUENCIES = (0.01, 0.03, 0.1, 0.3, 1.0)  # Hz
AMPLITUDE = 1.0  # m/s


def _sine_head(speed: float, frequency: float) -> Scenario:
    duration = max(60.0, 8 / frequency)
    t = np.arange(0.0, duration + 1e-9, 1 / (40 * frequency))
    v = speed + AMPLITUDE * np.sin(2 * np.pi * frequency * t)
    return Scenario(f"sine-{speed:g}-{frequency:g}", duration, speed, speed + 10.0, list(t),
                    list(v), -1.0, 0.0)  # fmt: skip


def _brake_pulse(speed: float = 20.0) -> Scenario:
    """The head brakes at 2 m/s² for 2 s and returns to its speed at 1 m/s²."""
    t = [0.0, 20.0, 22.0, 26.0, 90.0]
    v = [speed, speed, speed - 4.0, speed, speed]
    return Scenario("brake-pulse", 90.0, speed, speed + 10.0, t, v, -1.0, 0.0)


def test_behind_synthetic_heads_every_l2_ratio_is_at_most_1():
    """Speed sweeps of ±1 m/s from 0.01 to 1 Hz at 10, 20 and 30 m/s."""
    heads = [_sine_head(s, f) for s in SPEEDS for f in FREQUENCIES]
    worst = _worst_ratios(heads)
    assert max(worst.values()) <= 1.0, {k: round(v, 3) for k, v in worst.items() if v > 1.0}


def test_a_brake_pulse_is_amplified_by_the_switched_needs_alone():
    """Behind a brake pulse the shipped string amplifies: the floor's lead-braking need
    and the planner's stop plan bind for the first car and not for the next
    (docs/traffic.md). Without them (and the floor's stopping need, which binds the same
    way) the same cars damp it: the linear loop is string stable, the switching is not."""
    head = _brake_pulse()
    assert max(_worst_ratios([head]).values()) > 1.0
    needs = {"floor_lead_need": False, "floor_stop_horizon": 5.0, "approach": {"stop_horizon": 5.0}}
    off = settings_from_mapping(needs, "no switched needs")
    assert max(_worst_ratios([head], settings=off).values()) <= 1.0


def _worst_ratios(heads, **options) -> dict:
    starts = [[(h.speed0, -1.0)] * CARS for h in heads]
    frame = simulate_platoons(heads, starts, **options)
    worst = {}
    for head in heads:
        rows = frame[frame["platoon"] == head.name]
        assert not rows["gap"].le(0.0).any(), head.name
        worst[head.name] = max(string_metrics(*our_string(rows, CARS))["l2_ratio"])
    return worst


@pytest.mark.parametrize("k", range(len(bundled_pairs()) + 1))
def test_behind_every_recorded_head_every_l2_ratio_is_at_most_1(k):
    """Each bundled OpenACC pair's leader, and platoon 7's head (its whole platoon)."""
    trace = resolve_platoon("platoon7") if k == 0 else resolve_traces("openacc")[k - 1]
    got = platoon(trace, cars=CARS)
    assert max(got["ours"]["l2_ratio"]) <= 1.0, np.round(got["ours"]["l2_ratio"], 3)
    assert not got["frame"]["gap"].le(0.0).any()
