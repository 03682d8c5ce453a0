"""Vehicle.initial_state: the gear, lock-up and engine speed a car starts with."""

import numpy as np

from fuzzyacc.units import RPM, kmh_to_ms, ms_to_kmh
from fuzzyacc.vehicle import _plant as K

LIGHT = 0.25  # the throttle whose shift lines pick the starting gear


def _expected_gear(car, v):
    """The highest gear whose light-throttle downshift line lies below ``v`` (m/s)."""
    tr = car.params.transmission
    gear = 1
    for g in range(2, car.n_gears + 1):
        if ms_to_kmh(v) > np.interp(LIGHT, tr.schedule_throttle, tr.downshift_kmh[g - 2]):
            gear = g
    return gear


def test_each_car_starts_in_the_gear_the_schedule_holds(car):
    speeds = kmh_to_ms(np.arange(0.0, 231.0, 3.7))
    state = car.initial_state(speeds.size, speeds)
    gears = state.I[:, K.I_GEAR]
    assert list(gears) == [_expected_gear(car, v) for v in speeds]
    assert gears.min() == 1 and gears.max() == car.n_gears  # the whole range is exercised
    assert np.all(state.I[:, K.I_SHIFT_FROM] == gears)
    assert np.all(state.I[:, K.I_SHIFT_TO] == gears)


def test_lock_up_and_engine_speed_follow_the_wheels(car):
    p = car.params
    speeds = kmh_to_ms(np.arange(0.0, 231.0, 3.7))
    state = car.initial_state(speeds.size, speeds)
    gears = state.I[:, K.I_GEAR]
    turbine = speeds / p.wheels.rolling_radius * np.take(p.transmission.ratios, gears - 1)
    turbine *= p.transmission.final_drive
    locked = np.isin(gears, p.torque_converter.lockup_gears)
    locked &= turbine >= p.torque_converter.lockup_min_rpm * RPM
    assert locked.any() and not locked.all()
    assert np.array_equal(state.I[:, K.I_LOCKED] == 1, locked)
    assert np.array_equal(state.S[:, K.S_LOCK], locked.astype(float))
    we = state.S[:, K.S_WE]
    assert np.allclose(we[locked], turbine[locked], rtol=1e-12)
    assert np.all(we[~locked] >= p.engine.idle_rpm * RPM * (1 - 1e-12))


def test_a_batch_starts_as_its_cars_alone(car):
    speeds = [0.0, 8.0, 17.5, 33.0, 55.0]
    batch = car.initial_state(len(speeds), speeds)
    for b, v in enumerate(speeds):
        one = car.initial_state(1, v)
        assert np.array_equal(batch.S[b], one.S[0])
        assert np.array_equal(batch.I[b], one.I[0])
