"""A closed-loop test: the host's start and set speed, the vehicles around it, the road
and the radar.

SI units (s, m, m/s). The lead follows a piecewise-linear speed profile (knots
``lead_times``, ``lead_speeds``, held after the last) and is in the host's lane over
[``lead_in``, ``lead_out``): a cut-in enters at ``lead_in`` ``lead_gap0`` ahead of the
host, a cut-out leaves at ``lead_out``. ``lead_gap0 < 0`` starts the lead at the safe
distance of the controller's policy. ``others`` are more vehicles of the same kind; the
radar's target is the nearest of those in lane. The road has a grade (rise over run,
piecewise linear against the distance the host has driven) and an adhesion (a factor on
the tyres' friction coefficient). On a road with ``lanes`` every vehicle is somewhere
across it from the start (:class:`OtherVehicle`), the road may bend (``curvature_x``,
``curvature``: :mod:`.road`), and the target is the nearest the radar's tracker places
in the host's path.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..vehicle.fmu import FmuPlantSpec
from .road import Lanes


@dataclass(frozen=True)
class OtherVehicle:
    """A vehicle besides the lead: speed profile knots (s, m/s), gap when it enters the
    host's lane (m; < 0: the safe distance), and the lane window (s). On a road with
    lanes it is there from the start (window ``[0, inf)``, ``gap0`` its start gap, which
    may be negative: alongside or behind) and its lateral offset from the host's lane
    centre (m, left positive) moves through the knots ``lateral_t`` (s),
    ``lateral_d`` (m) along minimum-jerk lane changes; ``width`` and ``length`` (m)."""

    times: list[float]
    speeds: list[float]
    gap0: float
    t_in: float = 0.0
    t_out: float = np.inf
    name: str = ""
    lateral_t: tuple[float, ...] = (0.0,)
    lateral_d: tuple[float, ...] = (0.0,)
    width: float = 1.8
    length: float = 4.5


@dataclass(frozen=True)
class Radar:
    """The radar: range (m), noise standard deviations of range (m) and range rate
    (m/s), the probability that a control step's report is lost, and the latency (s);
    its field of view (full angle, rad), that of its near-range beam (rad) and how far
    it reaches (m), its azimuth noise (standard deviation, rad) and mounting (m ahead of
    and left of the front bumper's centre); its tracker's in-path
    half width (m; None: half the lane width), the margin a held target keeps beyond it
    (m), the time constant of its lateral filter (s), and the path it predicts for the
    host: its lane (``lane``: the road's geometry, as a map or a lane camera gives it)
    or the circle of its yaw rate over its speed (``yaw-rate``)."""

    max_range: float = 150.0
    range_noise: float = 0.0
    rate_noise: float = 0.0
    dropout: float = 0.0
    latency: float = 0.0
    field_of_view: float = np.radians(20.0)
    near_field_of_view: float = np.radians(90.0)
    near_range: float = 60.0
    azimuth_noise: float = 0.0
    mount_x: float = 0.0
    mount_y: float = 0.0
    half_width: float | None = None
    keep_margin: float = 0.5
    filter_time: float = 0.2
    path: str = "lane"  # the predicted path: the host's lane, or "yaw-rate"'s circle


@dataclass(frozen=True)
class CurveSpeed:
    """How the host's ACC slows for bends: the lateral acceleration it allows (m/s²),
    the deceleration it plans before a bend (m/s²) and how long before the bend it aims
    to be at the bend's speed (s)."""

    lateral_accel: float = 2.0
    decel: float = 0.7
    lead_time: float = 2.0


@dataclass
class Scenario:
    name: str
    duration: float  # s
    speed0: float  # m/s
    set_speed: float  # m/s
    lead_times: list[float] = field(default_factory=lambda: [0.0])  # s
    lead_speeds: list[float] = field(default_factory=lambda: [0.0])  # m/s
    lead_gap0: float = 0.0  # m
    lead_in: float = np.inf  # s: in lane from
    lead_out: float = np.inf  # s: in lane until
    description: str = ""
    policy: str = "constant-time-gap"  # safe-distance policy of the host's ACC
    others: list[OtherVehicle] = field(default_factory=list)
    road_x: list[float] = field(default_factory=lambda: [0.0])  # m driven
    road_grade: list[float] = field(default_factory=lambda: [0.0])  # rise over run
    adhesion: float = 1.0  # factor on the tyres' friction coefficient
    radar: Radar = field(default_factory=Radar)
    seed: int = 0  # of the radar's noise and dropouts
    beyond_authority: bool = False  # built to need more than the ACC may command
    vehicle: str | None = None  # the host's vehicle file or built-in name; the run's if None
    profile: str | None = None  # saturation profile; the run's if None
    control_dt: float | None = None  # s; the run's if None
    time_gap: float | None = None  # s: overrides the policy's time gap
    plant_fmu: FmuPlantSpec | None = None  # the host is this plant FMU, not our car
    # the road's plan view: curvature knots (m, 1/m; piecewise linear, straight beyond)
    curvature_x: list[float] = field(default_factory=lambda: [0.0])
    curvature: list[float] = field(default_factory=lambda: [0.0])
    lanes: Lanes | None = None  # None: a road of one line, vehicles in lane or not
    host_width: float = 1.8  # m
    curve_speed: CurveSpeed = field(default_factory=CurveSpeed)
    # the lead across the road (as :class:`OtherVehicle`'s) and its width and length (m)
    lead_lateral_t: tuple[float, ...] = (0.0,)
    lead_lateral_d: tuple[float, ...] = (0.0,)
    lead_size: tuple[float, float] = (1.8, 4.5)
    lead_name: str = "lead"

    @classmethod
    def from_dict(cls, data: dict, name: str = "scenario", base=None, seed: int | None = None):
        """A scenario from a mapping of a scenario file's fields, validated as a file is.

        Parameters
        ----------
        data : dict
            The fields of a scenario file (docs/scenarios.md), in the units of its keys
            (``speed_kmh``, ``gap_m``, ...).
        name : str
            The scenario's name; errors name it (``<name>: host.speed_kmh: ...``).
        base : path, optional
            The folder that files it names (vehicles, traces) are relative to; the
            working folder by default.
        seed : int, optional
            Overrides the run seed (ranges, the radar's noise).

        Returns
        -------
        Scenario
            In SI units.
        """
        from pathlib import Path

        from .files import parse_scenario

        where = f"<{name}>"
        return parse_scenario(data, where, name, Path(base) if base else Path.cwd(), seed)[0]

    def grade_at(self, position) -> np.ndarray:
        """Grade (rise over run) at ``position`` (m driven): piecewise linear between the
        road's knots, held beyond them."""
        return np.interp(position, self.road_x, self.road_grade)

    @property
    def has_lead(self) -> bool:
        return bool(np.isfinite(self.lead_in) or self.others)

    def vehicles(self) -> list[OtherVehicle]:
        """The lead (never in lane where there is none) and the others."""
        lead = OtherVehicle(list(self.lead_times), list(self.lead_speeds), self.lead_gap0,
                            self.lead_in, self.lead_out, self.lead_name, self.lead_lateral_t,
                            self.lead_lateral_d, *self.lead_size)  # fmt: skip
        return [lead, *self.others]

    @property
    def in_path_half_width(self) -> float:
        """The radar tracker's in-path half width (m): its own, or half the lane's."""
        if self.radar.half_width is not None:
            return self.radar.half_width
        return 0.5 * (self.lanes or Lanes()).width

    @property
    def n_vehicles(self) -> int:
        """How many :meth:`vehicles` there are (without making them)."""
        return 1 + len(self.others)
