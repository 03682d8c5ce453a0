"""Figures of closed-loop runs: speeds, accelerations with the command, gap with the
safe distance (the panels of the paper's Figures 16, 17, 19 and 20)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..metrics.run import smoothed_acceleration
from ..metrics.suite import collision_time, until_contact
from ..units import ms_to_kmh


def run_figure(frame, scenario, title: str, profile=None, mode_gear: bool = False,
               row: dict | None = None) -> Figure:  # fmt: skip
    """Speed, acceleration and (with a lead) gap panels of one scenario's run, and with
    ``mode_gear`` a panel of the ACC's mode and the gear. Time in following mode is
    shaded in every panel; a collision and each takeover request are marked.

    ``frame``: its rows of :func:`fuzzyacc.sim.simulate`; ``profile``: the saturation
    profile, whose limits are drawn; ``row``: its figures
    (:func:`fuzzyacc.metrics.suite.score`), for the takeover requests (without it only
    a collision is marked, read from the gap). The lines end at a collision, where the
    run ended.
    """
    hit = collision_time(frame) if row is None else row.get("collision_s")
    frame = until_contact(frame)
    t = frame["t"].to_numpy()
    has_lead = np.isfinite(frame["gap"].to_numpy()).any()
    n = 2 + has_lead + mode_gear
    fig = Figure(figsize=(8, 2.1 + 2.1 * n), layout="constrained")
    axes = fig.subplots(n, 1, sharex=True)
    fig.suptitle(title)
    ax = axes[0]
    ax.plot(t, ms_to_kmh(frame["speed"]), label="host")
    if has_lead:
        ax.plot(t, ms_to_kmh(frame["lead_speed"]), "--", label="vehicle ahead")
    if "set_speed" in frame:  # the record's: the road's bends lower it
        ax.plot(t, ms_to_kmh(frame["set_speed"]), color="grey", lw=0.8, ls=":", label="set speed")
    else:
        ax.axhline(ms_to_kmh(scenario.set_speed), color="grey", lw=0.8, ls=":", label="set speed")
    ax.set(ylabel="speed (km/h)")
    ax.legend(loc="best", fontsize=8)
    ax = axes[1]
    ax.plot(t, smoothed_acceleration(t, frame["speed"].to_numpy()), label="host (0.5 s mean)")
    ax.plot(t, frame["a_des"], lw=0.9, label="desired (a_des)")
    if profile is not None:
        for limit in (profile.a_min, profile.a_max):
            ax.axhline(limit, color="grey", lw=0.8, ls=":")
    ax.set(ylabel="acceleration (m/s²)")
    ax.legend(loc="best", fontsize=8)
    if has_lead:
        ax = axes[2]
        ax.plot(t, frame["gap"], label="gap")
        ax.plot(t, frame["d_safe"].where(frame["gap"].notna()), "--", label="safe distance")
        ax.set(ylabel="distance (m)")
        ax.legend(loc="best", fontsize=8)
    if mode_gear:
        ax = axes[-1]
        ax.step(t, frame["gear"], where="post", label="gear")
        ax.set(ylabel="gear", ylim=(0, 6.5))
        ax.legend(loc="best", fontsize=8)
    following = (frame["mode"] == "FC").to_numpy()
    takeovers = [] if row is None else row.get("takeover_requests") or []
    for k, ax in enumerate(axes):
        ax.fill_between(t, 0, 1, where=following, step="post", alpha=0.08, color="C2",
                        transform=ax.get_xaxis_transform(), lw=0,
                        label="following (FC)" if k == 0 else None)  # fmt: skip
        if hit is not None:
            ax.axvline(hit, color="#c00000", ls="--", lw=1.2, label="collision" if k == 0 else None)
        for n, at in enumerate(takeovers):
            ax.axvline(at, color="#e08000", ls="--", lw=1.0,
                       label="takeover request" if k == 0 and n == 0 else None)  # fmt: skip
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set(xlabel="time (s)")
    return fig
