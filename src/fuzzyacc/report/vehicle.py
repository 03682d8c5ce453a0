"""Figures of the plant: tractive force, shift map, engine map, a full-throttle run and
the lower controller's tracking."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..units import RPM, ms_to_kmh


def tractive_force(car) -> Figure:
    """Full-load tractive force per gear (lock-up closed) against speed, with road load."""
    p = car.params
    tr, eng = p.transmission, p.engine
    fig = Figure(figsize=(7, 4.5))
    ax = fig.add_subplot()
    v_all = np.linspace(0.5, 70, 400)
    for g, ratio in enumerate(tr.ratios, start=1):
        k = ratio * tr.final_drive / p.wheels.rolling_radius
        rpm = np.linspace(eng.speed_rpm[0], eng.limiter_rpm, 200)
        v = rpm * RPM / k
        force = np.interp(rpm, eng.speed_rpm, eng.full_load) * k * tr.efficiencies[g - 1]
        ax.plot(ms_to_kmh(v), force * tr.final_drive_efficiency / 1000, label=f"gear {g}")
    road = (
        p.body.rolling_resistance * p.body.mass * p.road.gravity
        + 0.5 * p.road.air_density * p.body.drag_coefficient * p.body.frontal_area * v_all**2
    )
    ax.plot(ms_to_kmh(v_all), road / 1000, "k--", label="road load (level)")
    ax.set(xlabel="speed (km/h)", ylabel="force (kN)", title="Tractive force at full load")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def shift_map(car) -> Figure:
    tr = car.params.transmission
    fig = Figure(figsize=(7, 4.5))
    ax = fig.add_subplot()
    for g, (up, down) in enumerate(zip(tr.upshift_kmh, tr.downshift_kmh), start=1):
        line = ax.plot(up, tr.schedule_throttle, "-", label=f"{g}->{g + 1}")[0]
        ax.plot(down, tr.schedule_throttle, "--", color=line.get_color(), label=f"{g + 1}->{g}")
    ax.set(xlabel="speed (km/h)", ylabel="throttle", title="Shift map (solid up, dashed down)")
    ax.legend(ncol=2, fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def engine_map(car) -> Figure:
    eng = car.params.engine
    fig = Figure(figsize=(7, 4.5))
    ax = fig.add_subplot()
    rpm = np.linspace(eng.speed_rpm[0], eng.speed_rpm[-1], 300)
    full = np.interp(rpm, eng.speed_rpm, eng.full_load)
    closed = np.interp(rpm, eng.closed_throttle_rpm, eng.closed_throttle)
    for th in (0.25, 0.5, 0.75):
        ax.plot(rpm, closed + th * (full - closed), color="0.6", lw=0.8)
    ax.plot(rpm, full, "C0", label="full load")
    ax.plot(rpm, closed, "C1", label="closed throttle")
    ax.set(
        xlabel="engine speed (rpm)", ylabel="torque (N m)", title="Engine map (grey: 25/50/75 %)"
    )
    power = ax.twinx()
    power.plot(rpm, full * rpm * RPM / 1000, "C2:", label="full-load power")
    power.set_ylabel("power (kW)")
    ax.legend(loc="lower center")
    ax.grid(alpha=0.3)
    return fig


def full_throttle_run(run) -> Figure:
    fig = Figure(figsize=(8, 7))
    axes = fig.subplots(4, 1, sharex=True)
    channels = [
        ("speed", "speed (km/h)", ms_to_kmh),
        ("gear", "gear", None),
        ("engine_speed", "engine (rpm)", None),
        ("converter_slip", "converter slip", None),
    ]
    for ax, (name, label, conv) in zip(axes, channels):
        y = run[name][0]
        ax.plot(run.t, conv(y) if conv else y)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Full-throttle run from a standstill")
    fig.tight_layout()
    return fig


def tracking(result) -> Figure:
    """RMS acceleration error per initial speed and target, steps and ramps."""
    frame = result.frame()
    fig = Figure(figsize=(10, 4))
    axes = fig.subplots(1, 2)
    for ax, shape in zip(axes, ("step", "ramp")):
        sub = frame[frame["shape"] == shape].pivot(
            index="target", columns="speed_kmh", values="rms"
        )
        im = ax.imshow(sub.values, origin="lower", cmap="viridis", vmin=0, vmax=0.15, aspect="auto")
        ax.set_xticks(range(sub.shape[1]), [f"{v:.0f}" for v in sub.columns])
        ax.set_yticks(range(sub.shape[0]), [f"{v:+.1f}" for v in sub.index])
        for i in range(sub.shape[0]):
            for j in range(sub.shape[1]):
                val = sub.values[i, j]
                ax.text(
                    j,
                    i,
                    "-" if np.isnan(val) else f"{val:.2f}",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="w",
                )
        ax.set(
            xlabel="initial speed (km/h)",
            ylabel="target a_des (m/s²)",
            title=f"{shape}s: RMS error (m/s²)",
        )
    fig.subplots_adjust(wspace=0.35, right=0.85)
    fig.colorbar(im, ax=axes, shrink=0.8)
    return fig
