"""Closed-loop simulation of ACC scenarios over a batch.

The upper controller runs at ``control_dt`` (50 Hz by default), the lower controller and
the plant at the plant's step inside it, all in one compiled call
(:mod:`._loop`). Results come as a pandas DataFrame, one row per recorded control step
and scenario, SI units, the state at time ``t`` and the command computed from it:

``scenario, t`` (s), ``speed`` (m/s), ``acceleration`` (m/s², the car's sensor),
``a_des`` (m/s², the upper controller's command), ``gap`` (m, bumper to bumper; NaN
without a vehicle in lane), ``d_safe`` (m), ``lead_speed`` (m/s, NaN without one),
``radar_range`` (m, -1 for none), ``mode`` (``CC``/``FC``), ``holding`` (standstill
hold), ``gear``, ``throttle`` (0..1), ``brake_pressure`` (MPa), ``position`` (m),
``lead_id`` (which of the scenario's vehicles is the one in lane ahead: 0 the lead, 1..
its others in order; -1 none), ``target_id`` (which of them the radar's tracker gave
the controller as its target, the same numbering: on a road with lanes it may differ
from ``lead_id``), ``set_speed`` (m/s, the set speed the controller was given: the
driver's, lowered for bends).
"""

from __future__ import annotations

from functools import cache
from itertools import chain

import numba
import numpy as np

from ..control import _target as T
from ..control.acc import loop_arrays
from ..control.registry import controller_spec, make_controller
from ..control.safe_distance import SafeDistance
from ..control.settings import DEFAULT_PROFILE
from ..errors import FuzzyaccError, SimulationError
from ..scenario import _kernels as K
from ..scenario.lead import Lead
from ..scenario.road import centrelines
from ..vehicle import DEFAULT_DT, Vehicle
from ._loop import CHANNELS, N_CH, Geometry, closed_loop, loop_scratch

PARALLEL_FROM = 64  # scenarios from which running on several threads pays
CHUNK_ROWS = 64  # the most rows a chunk runs together (see run_compiled)


@cache
def _default_car() -> Vehicle:
    """The built-in car, built once (a Vehicle is not changed by running it)."""
    return Vehicle()


def _held(rows) -> np.ndarray:
    """Knot lists of unequal length as one array, each row padded by holding its last
    knot (a profile held after its end)."""
    lengths = np.fromiter(map(len, rows), dtype=np.int64, count=len(rows))
    if lengths.min() < 1:
        raise ValueError("a knot list holds at least one knot")
    flat = np.fromiter(chain.from_iterable(rows), dtype=float, count=int(lengths.sum()))
    starts = np.cumsum(lengths) - lengths
    last = np.minimum(np.arange(lengths.max()), lengths[:, None] - 1)  # held after the end
    return flat[starts[:, None] + last]


def lead_of(scenarios, d_start) -> Lead:
    """The batch's vehicles, flattened (scenario by scenario, :meth:`Scenario.vehicles`);
    a ``gap0 < 0`` is the safe distance of its host at the start (``d_start``)."""
    cars = [(b, o) for b, s in enumerate(scenarios) for o in s.vehicles()]
    gap0 = np.array([o.gap0 for _, o in cars], dtype=float)
    host = np.array([b for b, _ in cars])
    return Lead(
        _held([o.times for _, o in cars]),
        _held([o.speeds for _, o in cars]),
        np.where(gap0 < 0, np.asarray(d_start)[host], gap0),
        np.array([o.t_in for _, o in cars], dtype=float),
        np.array([o.t_out for _, o in cars], dtype=float),
    )


def _first(scenarios) -> np.ndarray:
    """Index of each scenario's first vehicle in :func:`lead_of`'s rows, and the end."""
    return np.cumsum([0] + [s.n_vehicles for s in scenarios]).astype(np.int64)


def _road(scenarios):
    xs = _held([s.road_x for s in scenarios])
    grade = _held([s.road_grade for s in scenarios])
    return xs, grade, np.array([s.adhesion for s in scenarios], dtype=float)


def _radar(scenarios, control_dt: float):
    """Per-row radar parameters (``RD_*`` columns) and the history it needs (steps)."""
    rd = np.zeros((len(scenarios), K.RD_N))
    for b, s in enumerate(scenarios):
        r = s.radar
        rd[b, K.RD_RANGE], rd[b, K.RD_RANGE_NOISE] = r.max_range, r.range_noise
        rd[b, K.RD_RATE_NOISE], rd[b, K.RD_DROPOUT] = r.rate_noise, r.dropout
        rd[b, K.RD_SEED] = s.seed
        rd[b, K.RD_LATENCY] = round(r.latency / control_dt)
        # the beams as the tangents of their half angles (at most a quarter turn)
        beams = np.tan(0.5 * np.array([r.field_of_view, r.near_field_of_view]))
        rd[b, K.RD_FOV], rd[b, K.RD_NEAR_FOV] = beams
        rd[b, K.RD_NEAR_RANGE], rd[b, K.RD_AZIMUTH_NOISE] = r.near_range, r.azimuth_noise
        rd[b, K.RD_PATH] = K.PATH_YAW_RATE if r.path == "yaw-rate" else K.PATH_LANE
        rd[b, K.RD_MOUNT_X], rd[b, K.RD_MOUNT_Y] = r.mount_x, r.mount_y
        rd[b, K.RD_HALF_WIDTH], rd[b, K.RD_KEEP] = s.in_path_half_width, r.keep_margin
        rd[b, K.RD_FILTER] = control_dt / (r.filter_time + control_dt)
    return rd, int(rd[:, K.RD_LATENCY].max()) + 1


def geometry_of(scenarios, set_speed) -> Geometry:
    """The batch's plan view (:class:`._loop.Geometry`): its vehicles' lateral knots and
    sizes (in :func:`lead_of`'s order), its roads' curvature and centrelines, and the
    curve speed parameters under the drivers' ``set_speed`` (m/s)."""
    cars = [o for s in scenarios for o in s.vehicles()]
    s0, line_first, lines = centrelines([(s.curvature_x, s.curvature) for s in scenarios])
    cv = np.zeros((len(scenarios), T.CV_N))
    for b, s in enumerate(scenarios):
        c = s.curve_speed
        cv[b, T.CV_SET_SPEED], cv[b, T.CV_LATERAL], cv[b, T.CV_DECEL] = (
            set_speed[b], c.lateral_accel, c.decel)  # fmt: skip
        cv[b, T.CV_LEAD], cv[b, T.CV_WIDTH] = c.lead_time, s.host_width
    curv_s = _held([s.curvature_x for s in scenarios])
    curv_k = _held([s.curvature for s in scenarios])
    kmax = np.abs(curv_k).max(axis=1)  # the largest curvature: a road without is straight
    cv[:, T.CV_CURVED] = kmax > 0.0
    return Geometry(
        _held([o.lateral_t for o in cars]),
        _held([o.lateral_d for o in cars]),
        np.array([(o.width, o.length) for o in cars], dtype=float).reshape(-1, 2),
        curv_s,
        curv_k,
        lines,
        line_first,
        s0,
        kmax,
        cv,
        *T.bend_tables(cv, curv_s, curv_k),
    )


def _ahead(b: int, ahead) -> np.ndarray:
    if ahead is None:
        return np.full(b, -1, dtype=np.int64)
    ahead = np.asarray(ahead, dtype=np.int64)
    rows = np.arange(b)
    if ahead.shape != (b,) or not np.all((ahead == -1) | (ahead == rows - 1)):
        raise ValueError("ahead: one entry per scenario, each -1 or the row before")
    return ahead


def chunk_bounds(ahead: np.ndarray, nchunks: int, cuts=()) -> np.ndarray:
    """Row bounds of about ``nchunks`` even chunks that never split a platoon (a chunk
    starts only at a row whose vehicle ahead is a scenario's lead), cut also at the
    rows ``cuts`` (where a controller group starts)."""
    b = ahead.size
    starts = np.nonzero(ahead < 0)[0]
    if starts.size == 0 or starts[0] != 0:
        raise ValueError("ahead: the first row must follow its scenario's lead")
    if np.any(ahead[np.asarray(cuts, dtype=np.int64)] >= 0):
        raise ValueError("settings: a platoon's cars must share one controller group")
    targets = np.linspace(0, b, nchunks + 1)[1:-1]
    even = starts[np.minimum(np.searchsorted(starts, targets), starts.size - 1)]
    return np.unique(np.concatenate([[0], even, cuts, [b]])).astype(np.int64)


def settings_groups(settings, b: int) -> list[tuple]:
    """``(lo, hi, settings)`` of each run of rows with the same settings: ``settings``
    is one for the batch (an ACCSettings or None: the shipped ones) or a sequence, one
    per row."""
    if settings is None or not isinstance(settings, list | tuple):
        return [(0, b, settings)]
    if len(settings) != b:
        raise ValueError(f"settings: one per scenario ({b}), got {len(settings)}")
    out = []
    for i, own in enumerate(settings):
        if out and out[-1][2] is own:
            out[-1] = (out[-1][0], i + 1, own)
        else:
            out.append((i, i + 1, own))
    return out


class Batch:
    """Everything a run of a batch needs, built once: the car and its states, the
    controller named ``controller`` (:mod:`fuzzyacc.control.registry`; None: none, the
    caller steps its own; one per group of rows with their own settings), the vehicles,
    radar and road arrays, the record. :meth:`restart` and :meth:`control` make it
    ready to run again with other settings (a tuner's next generation). The ACC's
    safe distance under each scenario's policy places a ``safe`` start, whatever the
    controller. :func:`run_arrays` runs a compiled controller's batch in one compiled
    call; :mod:`.stepped` steps it from Python around any controller."""

    def __init__(self, scenarios, control_dt, profile, controller, car, every, settings, ahead):
        self.car = car = car or _default_car()
        self.scenarios = scenarios = list(scenarios)
        b = len(scenarios)
        self.dt = dt = DEFAULT_DT
        self.sub = round(control_dt / dt)
        if self.sub < 1 or abs(self.sub * dt - control_dt) > 1e-9:
            raise ValueError(f"control_dt must be a multiple of the plant step {dt} s")
        if not every >= 1:
            raise ValueError("every must be >= 1")
        self.control_dt, self.every = control_dt, every
        self.n = n = round(max(s.duration for s in scenarios) / control_dt)
        self.state = car.cruising_state(b, [s.speed0 for s in scenarios], dt=dt)
        self._start_state = self.state.copy()
        self.rec = np.full((b, (n + every - 1) // every, N_CH), np.nan)
        self.ahead = _ahead(b, ahead)
        self.rd, self.nbuf = _radar(scenarios, control_dt)
        self.first = _first(scenarios)
        self.road = _road(scenarios)
        self.geometry = geometry_of(scenarios, self.set_speeds)
        self.control(controller, profile, settings)

    def control(self, controller, profile, settings) -> None:
        """Make the controller ``controller`` (None: none) with ``settings`` (one, or
        one per row: :func:`settings_groups`), and place the vehicles whose start is the
        ``safe`` distance by its policies."""
        b = len(self.scenarios)
        policies = [s.policy for s in self.scenarios]
        self.groups = settings_groups(settings, b)
        self.controllers = []
        start = np.empty(b)
        vset, gaps = self.set_speeds, self.time_gaps
        for lo, hi, own in self.groups:
            rows = slice(lo, hi)
            if controller is not None:
                self.controllers.append(make_controller(
                    controller, vset[rows], self.control_dt, profile, policies[rows], gaps[rows],
                    own))  # fmt: skip
            start[rows] = SafeDistance.of(policies[rows], own, gaps[rows])(self.state.speed[rows])
        # one settings for the batch: its controller (the stepped loop steps it)
        self.controller = self.controllers[0] if len(self.controllers) == 1 else None
        self.lead = lead_of(self.scenarios, start)

    def restart(self) -> None:
        """Put the cars back where the batch started (to run it again)."""
        now, then = self.state, self._start_state
        for field in ("S", "I", "Q", "O", "C"):
            np.copyto(getattr(now, field), getattr(then, field))

    @property
    def set_speeds(self) -> np.ndarray:
        return np.array([s.set_speed for s in self.scenarios], dtype=float)

    @property
    def time_gaps(self) -> np.ndarray:
        """The drivers' time-gap settings (s), NaN where a scenario leaves it to the
        controller."""
        return np.array([np.nan if s.time_gap is None else s.time_gap for s in self.scenarios])

    def t(self) -> np.ndarray:
        return np.arange(self.rec.shape[1]) * self.every * self.control_dt


def run_arrays(
    scenarios,
    control_dt: float = 0.02,
    profile: str = DEFAULT_PROFILE,
    controller: str = "fuzzy-pid",
    car: Vehicle | None = None,
    every: int = 1,
    settings=None,
    ahead=None,
):
    """Run the batch in the compiled loop with ``controller`` (a compiled one of
    :mod:`fuzzyacc.control.registry`); returns ``(t, rec)`` with ``rec`` of shape (B,
    N, len(CHANNELS)), recorded every ``every`` control steps.

    ``ahead``: per row, -1 where the vehicle ahead is the scenario's lead (the default),
    or ``i - 1`` where row ``i`` follows row ``i - 1``'s car (a platoon: then the
    scenario's ``lead_gap0`` is the gap to that car at the start, and its lead profile
    is not used).

    ``settings``: the ACC's settings for the batch, or a list of them, one per row (rows
    that share the same object are one controller group: the candidates of a tuning
    run side by side in one call; their engines must share one structure)."""
    if not controller_spec(controller).compiled:
        raise ValueError(f"{controller} has no compiled step: simulate() steps it from Python")
    bt = Batch(scenarios, control_dt, profile, controller, car, every, settings, ahead)
    return run_compiled(bt)


def run_compiled(bt: Batch):
    """Run ``bt`` with its controllers in the compiled loop from its cars' state;
    returns ``(t, rec)`` as :func:`run_arrays` does (``rec`` is ``bt.rec``)."""
    b = bt.rec.shape[0]
    # a small batch in one chunk (one thread), a large one in chunks over all threads,
    # each of at most CHUNK_ROWS rows: a chunk runs its rows step by step, and what they
    # read in a step (state, tracks, the road's samples near each car) then stays in the
    # core's cache for the next one (measured on 10,000 scenarios with bends, four
    # vehicles each: 28 % faster than in 16 chunks; on straight roads of one line within
    # the machine's noise)
    nchunks = 1
    if b >= PARALLEL_FROM:
        nchunks = min(b, max(8 * numba.get_num_threads(), -(-b // CHUNK_ROWS)))
    bounds = chunk_bounds(bt.ahead, nchunks, [lo for lo, _, _ in bt.groups[1:]])
    s, lead, car = bt.state, bt.lead, bt.car
    # the threads take the chunks one at a time rather than half each: on a shared
    # machine one core may run slower, and the other then takes more (measured: 3 % faster
    # on average over six interleaved pairs of runs; the chunks are independent, so the
    # results are the same to the bit)
    with numba.parallel_chunksize(1):
        closed_loop(s.S, s.I, s.Q, s.O, s.C, *loop_arrays(bt.controllers),
                    lead.times, lead.speeds, lead.travelled, lead.gap0, lead.t_in, lead.t_out,
                    bt.first, bt.ahead, bt.rd, bt.geometry, *bt.road, bt.n, bt.control_dt,
                    bt.sub, bt.dt, car.step_parameters(bt.dt), car.lv, car.maps, car.coast,
                    bt.every, bounds, loop_scratch(bounds, bt.first, bt.nbuf), bt.rec)  # fmt: skip
    return bt.t(), bt.rec


def simulate(
    scenarios,
    control_dt: float = 0.02,
    profile: str = DEFAULT_PROFILE,
    controller: str = "fuzzy-pid",
    car: Vehicle | None = None,
    settings=None,
    ahead=None,
    timed: bool = False,
):
    """Run scenarios together in closed loop, one batch, and return their records.

    Parameters
    ----------
    scenarios : iterable of Scenario
        Each with its own safe-distance policy; a scenario's own ``vehicle``,
        ``profile`` and ``control_dt`` take the place of the arguments below, which are
        the defaults (scenarios that differ in them run in separate batches). A
        scenario whose host is a plant FMU (``plant_fmu``) runs against it.
    control_dt : float
        The upper controller's step (s); the lower controller and the plant step at the
        plant's 4 ms inside it.
    profile : str
        Saturation profile: ``paper`` or ``iso15622``.
    controller : str
        A registered controller (``fuzzyacc list controllers``). The ACC (``fuzzy-pid``
        and ``pid``) runs in the compiled loop, any other in the loop stepped from
        Python, which gives the same records to the bit for the ACC.
    car : Vehicle, optional
        The host car (the built-in one by default).
    settings : ACCSettings, optional
        The ACC's settings (``fuzzyacc.control.settings.load_settings``).
    ahead : array of int, optional
        Platoons: each row's car ahead (-1: its scenario's lead; see ``run_arrays``).
    timed : bool
        Step from Python and time the controller's step: ``frame.attrs["step_cost_us"]``
        is its mean wall time per car and control step (µs); a controller's own
        channels (the MPC's) become columns too.

    Returns
    -------
    pandas.DataFrame
        One row per recorded control step and scenario, SI units: ``scenario, t, speed,
        acceleration, a_des, gap, d_safe, lead_speed, radar_range, mode, holding, gear,
        throttle, brake_pressure, position, lead_id`` (the module's documentation says
        what each is).
    """
    import pandas as pd

    scenarios = list(scenarios)
    names = [s.name for s in scenarios]
    if len(set(names)) < len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise FuzzyaccError(f"scenario names are unique in a run: {', '.join(twice)} repeat")
    groups: dict[tuple, list[int]] = {}
    for i, s in enumerate(scenarios):
        key = (s.vehicle, s.profile or profile, s.control_dt or control_dt, s.plant_fmu)
        groups.setdefault(key, []).append(i)
    if ahead is not None and len(groups) > 1:
        raise ValueError("a platoon's scenarios must share vehicle, profile and control rate")
    if ahead is not None and any(s.plant_fmu for s in scenarios):
        raise ValueError("a platoon runs on our car, not on a plant FMU")
    frames: list = [None] * len(scenarios)
    stepped = timed or not controller_spec(controller).compiled
    spent = steps = 0.0
    for (vehicle, prof, dt, plant_fmu), rows in groups.items():
        batch = [scenarios[i] for i in rows]
        the_car = car if vehicle is None else car_of(vehicle)
        extra = {}
        if plant_fmu is not None:  # one at a time: an FMU runs once at a time
            from .fmu_plant import run_fmu_plant

            for i, s in zip(rows, batch, strict=True):
                t, rec = run_fmu_plant(s, controller, dt, prof, the_car, settings)
                frames[i] = run_frame(s, t, rec[0])
            continue
        if not stepped:
            t, rec = run_arrays(batch, dt, prof, controller, the_car, settings=settings,
                                ahead=ahead)  # fmt: skip
        else:
            from .stepped import run_stepped

            t, rec, extra, cost = run_stepped(batch, controller, dt, prof, the_car,
                                              settings=settings, ahead=ahead)  # fmt: skip
            spent, steps = spent + cost * rec.shape[0] * t.size, steps + rec.shape[0] * t.size
        for j, (i, s) in enumerate(zip(rows, batch, strict=True)):
            frames[i] = run_frame(s, t, rec[j], {k: v[j] for k, v in extra.items()})
    frame = pd.concat(frames, ignore_index=True)
    if stepped and steps:
        frame.attrs["step_cost_us"] = 1e6 * spent / steps
    return frame


def run_frame(s, t, rec, extra=None):
    """One scenario's record ``rec`` (N, len(CHANNELS)) at ``t`` as :func:`simulate`'s
    DataFrame rows (``extra``: more channels by name)."""
    import pandas as pd

    keep = t < s.duration - 1e-9
    _check_finite(s.name, t[keep], rec[keep])
    data = {"scenario": s.name, "t": t[keep]}
    data.update({key: rec[keep, k] for k, key in enumerate(CHANNELS)})
    data.update({key: x[keep] for key, x in (extra or {}).items()})
    frame = pd.DataFrame(data)
    frame["mode"] = np.where(frame.pop("following") > 0.5, "FC", "CC")
    frame["holding"] = frame["holding"] > 0.5
    frame["gear"] = frame["gear"].astype(int)
    frame["lead_id"] = frame["lead_id"].astype(int)
    frame["target_id"] = frame["target_id"].astype(int)
    return frame


#: the host's motion and command, finite in every run that has a verdict (the others
#: may be NaN: no lead, no gap, a plant FMU that reports no throttle)
HOST_CHANNELS = ("speed", "acceleration", "a_des", "position")


def _check_finite(name: str, t, rec) -> None:
    """Raise :class:`SimulationError` where a host channel of ``rec`` is not finite: a run
    with a NaN or an infinity has no verdict, safe or not."""
    cols = [CHANNELS.index(c) for c in HOST_CHANNELS]
    bad = ~np.isfinite(rec[:, cols])
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise SimulationError(
            f"scenario {name}: {HOST_CHANNELS[col]} is not finite from t = {t[row]:.3g} s; "
            "the run has no verdict (its inputs lie outside what the models hold)"
        )


def car_of(spec: str | None) -> Vehicle:
    """The car of a scenario's ``vehicle`` (a file or built-in name; None: the built-in
    car), built once per name."""
    return _default_car() if spec is None else _car(spec)


@cache
def _car(spec: str) -> Vehicle:
    from ..vehicle import load_vehicle

    return Vehicle(load_vehicle(spec))
