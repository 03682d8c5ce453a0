"""The PID: closed-form responses, anti-windup, no derivative kick, bumpless transfer."""

import numpy as np
import pytest

from fuzzyacc.control import PID, PIDState


def first_order_plant(pid, state, setpoint, steps, gains, dt, tau=1.0):
    """y' = (u - y)/tau, exact discretisation; returns y and u traces."""
    y = np.zeros(state.integral.shape)
    ys, us = [], []
    decay = np.exp(-dt / tau)
    for _ in range(steps):
        u = pid.step(state, setpoint - y, y, *gains)
        y = decay * y + (1 - decay) * u
        ys.append(y.copy())
        us.append(u.copy())
    return np.array(ys), np.array(us)


def test_proportional_only_settles_at_the_closed_form_offset():
    dt = 0.01
    pid = PID(dt)
    kp = np.array([1.0, 3.0])
    ys, _ = first_order_plant(pid, PIDState.zeros(2), 1.0, 2000, (kp, 0.0, 0.0), dt)
    np.testing.assert_allclose(ys[-1], kp / (1 + kp), rtol=1e-6)  # steady state kp/(1+kp)


def test_integral_removes_the_offset():
    dt = 0.01
    ys, _ = first_order_plant(PID(dt), PIDState.zeros(1), 1.0, 3000, (1.0, 1.0, 0.0), dt)
    assert ys[-1, 0] == pytest.approx(1.0, abs=1e-4)


def test_anti_windup_keeps_the_integral_from_running_away():
    dt = 0.01
    limited = PID(dt, u_min=-0.5, u_max=0.5)
    state = PIDState.zeros(1)
    _, us = first_order_plant(limited, state, 1.0, 1000, (1.0, 5.0, 0.0), dt)  # unreachable
    assert us.max() <= 0.5 and state.integral[0] < 1.0  # the integral stopped growing
    # when the set point becomes reachable the output leaves the limit at once
    _, us2 = first_order_plant(limited, state, 0.2, 10, (1.0, 5.0, 0.0), dt)
    assert us2[-1, 0] < 0.5


def test_no_derivative_kick_on_a_setpoint_step():
    dt = 0.01
    pid = PID(dt, tau_d=0.05)
    state = PIDState.zeros(1)
    pid.step(state, np.zeros(1), np.zeros(1), 0.0, 0.0, 1.0)
    u = pid.step(state, np.ones(1), np.zeros(1), 0.0, 0.0, 1.0)  # set point jumps, y flat
    assert u[0] == 0.0


def test_derivative_of_a_ramp_measurement():
    dt = 0.01
    pid = PID(dt, tau_d=0.05)
    state = PIDState.zeros(1)
    for k in range(500):
        u = pid.step(state, np.zeros(1), np.array([0.3 * k * dt]), 0.0, 0.0, 2.0)
    assert u[0] == pytest.approx(-2.0 * 0.3, rel=1e-6)  # filtered rate converges to 0.3


def test_bumpless_transfer():
    dt = 0.01
    pid = PID(dt)
    state = PIDState.zeros(1)
    error = np.array([0.4])
    pid.track(state, applied=np.array([1.7]), error=error, kp=2.0)
    u = pid.step(state, error, np.zeros(1), 2.0, 0.0, 0.0)
    assert u[0] == pytest.approx(1.7)


def test_bad_settings_refused():
    with pytest.raises(ValueError):
        PID(0.0)
