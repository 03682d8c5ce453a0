"""Closed-loop simulation of ACC scenarios over a batch.

The upper controller runs at ``control_dt`` (50 Hz by default), the lower controller and
the plant at the plant's step inside it. Results come as a pandas DataFrame, one row per
control step and scenario, SI units:

``scenario, t`` (s), ``speed`` (m/s), ``acceleration`` (m/s²), ``a_des`` (m/s²),
``gap`` (m, NaN without a lead in lane), ``d_safe`` (m), ``lead_speed`` (m/s),
``radar_range`` (m, -1 for none), ``mode`` (``CC``/``FC``), ``gear``, ``throttle``,
``brake_pressure`` (MPa).
"""

from __future__ import annotations

import numpy as np

from ..control.acc import ACC
from ..scenario.lead import Lead
from ..scenario.radar import radar
from ..vehicle import DEFAULT_DT, Vehicle


def simulate(scenarios, control_dt: float = 0.02, profile: str = "paper",
             policy: str = "paper", fuzzy: bool = True, car: Vehicle | None = None):  # fmt: skip
    """Run scenarios (``scenario.paper.Scenario``) together; returns a DataFrame."""
    import pandas as pd

    car = car or Vehicle()
    scenarios = list(scenarios)
    b = len(scenarios)
    dt = DEFAULT_DT
    sub = round(control_dt / dt)
    if abs(sub * dt - control_dt) > 1e-9:
        raise ValueError(f"control_dt must be a multiple of the plant step {dt} s")
    duration = max(s.duration for s in scenarios)
    n = round(duration / control_dt)
    state = car.initial_state(b, [s.speed0 for s in scenarios], dt=dt)
    acc = ACC([s.set_speed for s in scenarios], control_dt, profile, policy, fuzzy)
    k = max(len(s.lead_times) for s in scenarios)
    pad = lambda xs: list(xs) + [xs[-1]] * (k - len(xs))  # noqa: E731
    gap0 = np.array([s.lead_gap0 for s in scenarios])
    d0 = acc.policy_params["standstill_gap"] + acc.policy_params["time_gap"] * state.speed
    lead = Lead(np.array([pad(s.lead_times) for s in scenarios], dtype=float),
                np.array([pad(s.lead_speeds) for s in scenarios], dtype=float),
                np.where(gap0 < 0, d0, gap0), np.array([s.lead_in for s in scenarios]),
                np.array([s.lead_out for s in scenarios]))  # fmt: skip
    # the lead's position when it appears is set by its gap then (cut-in)
    lead_offset = np.zeros(b)
    appeared = np.zeros(b, dtype=bool)
    rec = {key: np.full((b, n), np.nan) for key in
           ("speed", "acceleration", "a_des", "gap", "d_safe", "lead_speed", "radar_range",
            "gear", "throttle", "brake_pressure", "following")}  # fmt: skip
    for i in range(n):
        t = i * control_dt
        present = lead.present(t)
        travelled, v_lead = lead.state(t)
        new = present & ~appeared
        if new.any():  # place the lead gap0 ahead at the moment it enters the lane
            lead_offset[new] = (state.position[new] + lead.gap0[new]) - travelled[new]
            appeared |= new
        x_lead = travelled + lead_offset
        gap = np.where(present, x_lead - state.position, np.nan)
        rng, rate = radar(np.nan_to_num(gap, nan=-1.0), v_lead - state.speed, present)
        a_des = acc.step(rng, rate, state.speed, state.acceleration)
        # lower controller and plant over the control step: one compiled call
        th = car.follow(state, a_des, sub * dt, dt=dt, every=sub)["throttle_command"][:, -1]
        values = {
            "speed": state.speed, "acceleration": state.acceleration, "a_des": a_des,
            "gap": gap, "d_safe": acc.d_safe, "lead_speed": np.where(present, v_lead, np.nan),
            "radar_range": rng, "gear": state.gear, "throttle": th,
            "brake_pressure": state.brake_pressure, "following": acc.following,
        }  # fmt: skip
        for key, val in values.items():
            rec[key][:, i] = val
    t = (np.arange(n) + 1) * control_dt
    frames = []
    for j, s in enumerate(scenarios):
        keep = t <= s.duration + 1e-9
        data = {"scenario": s.name, "t": t[keep]}
        data.update({key: rec[key][j, keep] for key in rec})
        frame = pd.DataFrame(data)
        frame["mode"] = np.where(frame.pop("following") > 0, "FC", "CC")
        frames.append(frame)
    return pd.concat(frames, ignore_index=True)
