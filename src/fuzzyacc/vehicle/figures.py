"""Sanity figures of a plant: what a correct car should land near (vehicle.md).

Each figure is measured on the model (a run of the plant) and, where one exists, set
beside the closed form it should agree with.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import RPM, kmh_to_ms, ms_to_kmh
from . import _plant as K
from .model import DEFAULT_DT, Vehicle


@dataclass
class Figures:
    """The sanity figures, SI units except where the name says (rpm, km/h)."""

    stall_rpm: float
    zero_to_100_s: float
    top_speed_kmh: float
    coast_decel_100: float  # m/s², measured, top gear, throttle closed
    coast_decel_100_formula: float  # m/s², road load + engine and gearbox drag
    road_load_decel_100: float  # m/s², road load alone (neutral)
    full_brake_demand: float  # m/s², 10 MPa against the mass, before adhesion
    full_brake_decel: float  # m/s², measured, 10 MPa from 100 km/h
    adhesion_decel: float  # m/s², mu * g

    def table(self) -> list[tuple[str, str, str]]:
        """(figure, ours, vehicle.md's) rows."""
        return [
            ("torque converter stall speed", f"{self.stall_rpm:.0f} rpm", "about 1950 rpm"),
            ("full throttle 0-100 km/h", f"{self.zero_to_100_s:.2f} s", "8.5-10 s [est]"),
            ("top speed", f"{self.top_speed_kmh:.1f} km/h", "210-230 km/h [est]"),
            (
                "coasting at 100 km/h, top gear",
                f"{self.coast_decel_100:.3f} m/s²",
                f"formula {self.coast_decel_100_formula:.3f} m/s²",
            ),
            (
                "  of which road load alone",
                f"{self.road_load_decel_100:.3f} m/s²",
                "-0.3 to -0.5 m/s² [derived]",
            ),
            (
                "full brake (10 MPa), demand",
                f"{self.full_brake_demand:.2f} m/s²",
                "about -9.5 m/s²",
            ),
            (
                "full brake from 100 km/h, achieved",
                f"{self.full_brake_decel:.2f} m/s²",
                f"capped by mu g = {self.adhesion_decel:.2f} m/s²",
            ),
        ]


def stall_speed_rpm(car: Vehicle) -> float:
    """Engine speed where full-load torque equals the converter's pump torque at SR = 0."""
    eng, tc = car.params.engine, car.params.torque_converter
    lo, hi = eng.speed_rpm[0], eng.limiter_rpm
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        pump = (mid * RPM / tc.capacity_factor[0]) ** 2
        if np.interp(mid, eng.speed_rpm, eng.full_load) > pump:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def full_throttle(car: Vehicle, duration: float = 150.0, dt: float = DEFAULT_DT):
    """A full-throttle run from a standstill, recorded every 0.01 s."""
    return car.run(
        car.initial_state(1, 0.0, dt=dt),
        duration,
        throttle=1.0,
        dt=dt,
        every=max(1, round(0.01 / dt)),
    )


def coast_formula(car: Vehicle, speed: float) -> tuple[float, float]:
    """Closed-form coasting deceleration (m/s²) in the gear the car holds at ``speed``,
    lock-up closed: (road load + engine drag + gearbox drag, road load alone)."""
    state = car.initial_state(1, speed)
    gear = int(state.gear[0])
    p = car.params
    tr = p.transmission
    ratio = tr.ratios[gear - 1] * tr.final_drive
    eff = tr.efficiencies[gear - 1] * tr.final_drive_efficiency
    wt = speed / p.wheels.rolling_radius * ratio
    engine = np.interp(wt / RPM, p.engine.closed_throttle_rpm, p.engine.closed_throttle)
    drag = tr.drag_torque[0] + tr.drag_torque[1] * wt / RPM / 1000.0
    f_engine = (engine - drag) * ratio / eff / p.wheels.rolling_radius  # power flows back
    road = (
        p.body.rolling_resistance * p.body.mass * p.road.gravity
        + 0.5 * p.road.air_density * p.body.drag_coefficient * p.body.frontal_area * speed**2
    )
    m_eff = K.driveline_mass(gear, True, car.pv, np.asarray(tr.ratios), np.asarray(tr.inertias))
    m_neutral = p.body.mass + 4 * p.wheels.spin_inertia / p.wheels.rolling_radius**2
    return (f_engine - road) / m_eff, -road / m_neutral


def measure(car: Vehicle | None = None, dt: float = DEFAULT_DT) -> Figures:
    car = car or Vehicle()
    run = full_throttle(car, dt=dt)
    v_kmh = ms_to_kmh(run["speed"][0])
    reached = np.nonzero(v_kmh >= 100.0)[0]
    zero_to_100 = float(run.t[reached[0]]) if reached.size else float("nan")
    v100 = float(kmh_to_ms(100.0))
    coast = car.run(car.initial_state(1, v100, dt=dt), 1.0, dt=dt)
    decel = float(np.mean(coast["acceleration"][0, int(0.2 / dt) :]))
    formula, road = coast_formula(car, v100)
    brake = car.run(car.initial_state(1, v100, dt=dt), 1.5, brake_pressure=10.0, dt=dt)
    achieved = float(np.mean(brake["acceleration"][0, int(0.5 / dt) :]))
    pv = car.pv
    demand = -2 * (pv[K.P_KF] + pv[K.P_KR] * pv[K.P_REAR_RATIO]) * 10.0 / pv[K.P_R] / pv[K.P_MASS]
    return Figures(
        stall_rpm=stall_speed_rpm(car),
        zero_to_100_s=zero_to_100,
        top_speed_kmh=float(v_kmh.max()),
        coast_decel_100=decel,
        coast_decel_100_formula=formula,
        road_load_decel_100=road,
        full_brake_demand=float(demand),
        full_brake_decel=achieved,
        adhesion_decel=-car.params.road.adhesion * car.params.road.gravity,
    )
