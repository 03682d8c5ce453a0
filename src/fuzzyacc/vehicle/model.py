"""The vehicle: parameters packed for the compiled plant, its state, and runs.

>>> car = Vehicle()                                   # the default C-class hatchback
>>> state = car.initial_state(batch=3, speed=[0, 10, 30])   # m/s, one per car
>>> run = car.run(state, duration=10.0, throttle=1.0)       # full throttle, 10 s
>>> run.frame()                                       # pandas: one row per step and car

Every array has a leading batch axis: one car is a batch of one. ``run`` and ``follow``
compile the whole run (all cars, all steps) into one loop.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba as nb
import numpy as np

from .._numeric import NoAlias, jit, prange_only
from ..units import RPM, kmh_to_ms, ms_to_kmh
from . import _lower as L
from . import _plant as K
from .params import VehicleParams, load_vehicle

#: Plant integration step (s). docs/vehicle.md shows the convergence that justifies it.
DEFAULT_DT = 0.004

#: Recorded channels: name -> (column in the output array or state, unit).
CHANNELS = {
    "speed": "m/s",
    "position": "m",
    "acceleration": "m/s^2",
    "engine_speed": "rpm",
    "gear": "-",
    "converter_slip": "-",
    "locked": "-",
    "throttle": "-",
    "brake_pressure": "MPa",
    "engine_torque": "N m",
    "tyre_force": "N",
    "drive_force": "N",
    "brake_force": "N",
    "rolling_resistance": "N",
    "aero_drag": "N",
    "grade_force": "N",
    "wheel_force": "N",
    "turbine_speed": "rpm",
    "throttle_command": "-",
    "brake_command": "MPa",
    "a_des": "m/s^2",
}
N_CH = len(CHANNELS)


@dataclass
class VehicleState:
    """State of a batch of cars; columns named in :mod:`._plant`."""

    S: np.ndarray  # (B, S_N) float state
    I: np.ndarray  # (B, I_N) integer state
    Q: np.ndarray  # (B, lag) brake dead-time buffer
    O: np.ndarray  # (B, O_N) outputs of the last step
    C: np.ndarray  # (B, C_N) lower controller state

    @property
    def speed(self) -> np.ndarray:
        """Speed (m/s)."""
        return self.S[:, K.S_V]

    @property
    def position(self) -> np.ndarray:
        """Distance travelled (m)."""
        return self.S[:, K.S_X]

    @property
    def acceleration(self) -> np.ndarray:
        """Acceleration of the last step (m/s²): what the car's own sensor reports."""
        return self.S[:, K.S_A]

    @property
    def engine_rpm(self) -> np.ndarray:
        return self.S[:, K.S_WE] / RPM

    @property
    def gear(self) -> np.ndarray:
        return self.I[:, K.I_GEAR]

    @property
    def locked(self) -> np.ndarray:
        """Lock-up clutch closed."""
        return self.I[:, K.I_LOCKED] != 0

    @property
    def brake_pressure(self) -> np.ndarray:
        """Brake pressure (MPa) after the hydraulic lag."""
        return self.S[:, K.S_P]

    def copy(self) -> VehicleState:
        return VehicleState(*(a.copy() for a in (self.S, self.I, self.Q, self.O, self.C)))

    def observe(self, speed, acceleration, position=None, engine_rpm=None, gear=None,
                locked=None) -> None:  # fmt: skip
        """Set what the radar and the lower controller read of cars measured elsewhere
        (a plant FMU's outputs): speed (m/s), acceleration (m/s²), position (m), engine
        speed (rpm), gear, lock-up closed; each one for all or (B,), None: left as is."""
        self.S[:, K.S_V] = speed
        self.S[:, K.S_A] = acceleration
        if position is not None:
            self.S[:, K.S_X] = position
        if engine_rpm is not None:
            self.S[:, K.S_WE] = np.asarray(engine_rpm, dtype=float) * RPM
        if gear is not None:
            self.I[:, K.I_GEAR] = gear
        if locked is not None:
            self.I[:, K.I_LOCKED] = np.asarray(locked) != 0


@dataclass
class Run:
    """Recorded channels of a run: ``data[name]`` is (B, T); ``t`` (T,) in s."""

    t: np.ndarray
    data: dict[str, np.ndarray] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def frame(self):
        """pandas DataFrame, one row per recorded step and car (SI units, rpm for speeds
        of rotation), columns ``car``, ``t`` and the channels."""
        import pandas as pd

        b, n = next(iter(self.data.values())).shape
        cols = {"car": np.repeat(np.arange(b), n), "t": np.tile(self.t, b)}
        cols.update({k: v.reshape(-1) for k, v in self.data.items()})
        return pd.DataFrame(cols)


class Vehicle:
    """The plant (and its lower controller) for one parameter set."""

    def __init__(self, params: VehicleParams | str = "c-class-hatchback"):
        self.params = load_vehicle(params) if isinstance(params, str) else params
        self.pv, self.maps, self.lv = _pack(self.params)
        # settled coasting torque of the open converter against turbine speed, for the
        # lower controller's drive/brake switch; a uniform grid, which the controller
        # indexes by division (a search through 501 knots cost more than the whole plant)
        wt = np.linspace(0.0, 1000.0, 501)
        ct = np.array([L.coast_torque(w, self.pv, *self.maps[:5]) for w in wt])
        self.coast = (wt, with_slopes(wt, ct))

    @property
    def n_gears(self) -> int:
        return len(self.params.transmission.ratios)

    def step_parameters(self, dt: float) -> np.ndarray:
        """The packed parameters the kernels step with at plant step ``dt`` (s): the
        exact lag gains of that step precomputed."""
        pv = self.pv.copy()
        pv[K.P_DT] = dt
        pv[K.P_GAIN_B] = 1.0 - np.exp(-dt / pv[K.P_TAU_B])
        pv[K.P_GAIN_E] = 1.0 - np.exp(-dt / pv[K.P_TAU_E])
        pv[K.P_GAIN_K] = 1.0 - np.exp(-dt / K.SLIP_LAG)
        return pv

    def full_load_acceleration(self, speed, gear) -> np.ndarray:
        """Acceleration (m/s²) full throttle gives at ``speed`` (m/s) in ``gear`` with the
        converter locked, on a level road: what a demand can be held to."""
        p = self.params
        tr, eng = p.transmission, p.engine
        v = np.asarray(speed, dtype=float)
        g = np.asarray(gear, dtype=int)
        ratio = np.asarray(tr.ratios)[g - 1] * tr.final_drive
        wt = v / p.wheels.rolling_radius * ratio
        rpm = np.clip(wt / RPM, eng.speed_rpm[0], eng.limiter_rpm)
        torque = np.interp(rpm, eng.speed_rpm, eng.full_load) - (
            tr.drag_torque[0] + tr.drag_torque[1] * rpm / 1000.0
        )
        eff = np.asarray(tr.efficiencies)[g - 1] * tr.final_drive_efficiency
        road = p.body.rolling_resistance * p.body.mass * p.road.gravity + 0.5 * (
            p.road.air_density * p.body.drag_coefficient * p.body.frontal_area * v**2
        )
        m_eff = (
            p.body.mass
            + 4 * p.wheels.spin_inertia / p.wheels.rolling_radius**2
            + (np.asarray(tr.inertias)[g - 1] + eng.inertia)
            * (ratio / p.wheels.rolling_radius) ** 2
        )
        return (torque * ratio * eff / p.wheels.rolling_radius - road) / m_eff

    # -- state ------------------------------------------------------------------------
    def initial_state(
        self, batch: int = 1, speed=0.0, dt: float = DEFAULT_DT, brake_pressure=0.0
    ) -> VehicleState:
        """Cars rolling at ``speed`` (m/s) in the gear the schedule holds at light throttle,
        lock-up closed where the rules allow it, steady brake pressure ``brake_pressure``."""
        v = np.broadcast_to(np.asarray(speed, dtype=float), (batch,)).copy()
        if np.any(v < 0) or not np.all(np.isfinite(v)):
            raise ValueError("initial speed must be finite and >= 0")
        p = self.params
        lag = round(p.brakes.dead_time / dt)
        S = np.zeros((batch, K.S_N))
        I = np.zeros((batch, K.I_N), dtype=np.int64)
        S[:, K.S_V] = v
        S[:, K.S_P] = brake_pressure
        S[:, K.S_SINCE_SHIFT] = p.transmission.min_time_between_shifts
        tr = p.transmission
        knots = np.arange(len(tr.schedule_throttle))
        light = np.interp(0.25, tr.schedule_throttle, knots)
        gear = np.ones(batch, dtype=np.int64)
        for g in range(2, self.n_gears + 1):  # highest gear not due to downshift
            gear[ms_to_kmh(v) > np.interp(light, knots, tr.downshift_kmh[g - 2])] = g
        wt = v / p.wheels.rolling_radius * np.asarray(tr.ratios)[gear - 1] * tr.final_drive
        lockable = np.isin(gear, p.torque_converter.lockup_gears)
        locked = lockable & (wt >= p.torque_converter.lockup_min_rpm * RPM)
        for col in (K.I_GEAR, K.I_SHIFT_FROM, K.I_SHIFT_TO):
            I[:, col] = gear
        I[:, K.I_LOCKED] = locked
        S[:, K.S_LOCK] = locked
        S[:, K.S_WE] = np.where(locked, wt, np.maximum(p.engine.idle_rpm * RPM, wt))
        Q = np.full((batch, lag), float(brake_pressure))
        return VehicleState(S, I, Q, np.zeros((batch, K.O_N)), np.zeros((batch, L.C_N)))

    def cruising_state(
        self, batch: int = 1, speed=0.0, dt: float = DEFAULT_DT, settle: float = 5.0
    ) -> VehicleState:
        """Cars cruising steadily at ``speed`` (m/s): the lower controller has held
        ``a_des = 0`` for ``settle`` seconds (throttle, converter and its integral at
        their road-load values), then speed and position are set back to ``speed`` and 0,
        and the engine to the speed the wheels give (exact with lock-up closed). Without
        this a run opens with the powertrain's own start-up transient (throttle rising
        from zero, a kick-down), which no driver hands over to an ACC."""
        state = self.initial_state(batch, speed, dt)
        v0 = state.S[:, K.S_V].copy()
        if settle > 0:
            self.follow(state, 0.0, settle, dt=dt, every=round(settle / dt))
        drift = np.where(state.S[:, K.S_V] > 0, v0 / np.maximum(state.S[:, K.S_V], 1e-9), 1.0)
        locked = state.I[:, K.I_LOCKED] == 1
        state.S[:, K.S_WE] = np.where(locked, state.S[:, K.S_WE] * drift, state.S[:, K.S_WE])
        state.S[:, K.S_V] = v0
        state.S[:, K.S_X] = 0.0
        state.S[:, K.S_A] = 0.0
        return state

    # -- stepping ---------------------------------------------------------------------
    def step(
        self,
        state: VehicleState,
        throttle,
        brake_pressure,
        dt: float = DEFAULT_DT,
        grade=0.0,
        adhesion=1.0,
    ) -> VehicleState:
        """Advance every car by ``dt`` (s): throttle 0..1, brake pressure command (MPa),
        grade (rise over run), adhesion as a factor of the road's. In place; returns it."""
        b = state.S.shape[0]
        args = [
            np.broadcast_to(np.asarray(a, dtype=float), (b,))
            for a in (throttle, brake_pressure, grade, adhesion)
        ]
        pv = self.step_parameters(dt)
        _step_batch(state.S, state.I, state.Q, state.O, *args, dt, pv, self.maps)
        return state

    def command(self, state: VehicleState, a_des, dt: float = DEFAULT_DT, grade=0.0,
                adhesion=1.0):  # fmt: skip
        """Lower controller: throttle and brake pressure command for ``a_des`` (m/s²) on
        ``grade`` (rise over run) with ``adhesion`` (a factor of the road's)."""
        b = state.S.shape[0]
        a, g, mu = (np.broadcast_to(np.asarray(x, dtype=float), (b,))
                    for x in (a_des, grade, adhesion))  # fmt: skip
        th, pb = np.empty(b), np.empty(b)
        pv = self.step_parameters(dt)
        _command_batch(a, state.C, state.S, state.I, dt, self.lv, pv, self.maps, self.coast, g, mu,
                       th, pb)  # fmt: skip
        return th, pb

    # -- whole runs -------------------------------------------------------------------
    def run(
        self,
        state: VehicleState,
        duration: float,
        throttle=0.0,
        brake_pressure=0.0,
        grade=0.0,
        adhesion=1.0,
        dt: float = DEFAULT_DT,
        every: int = 1,
    ) -> Run:
        """Open loop: pedal ``throttle`` and brake pressure command held (or given per
        step as (B, N) arrays). Records every ``every``-th step."""
        return self._run(
            state, duration, dt, every, throttle, brake_pressure, None, grade, adhesion
        )

    def follow(
        self,
        state: VehicleState,
        a_des,
        duration: float,
        grade=0.0,
        adhesion=1.0,
        dt: float = DEFAULT_DT,
        every: int = 1,
    ) -> Run:
        """Lower controller and plant together: follow desired acceleration ``a_des``
        (m/s², held or (B, N) per step)."""
        return self._run(state, duration, dt, every, 0.0, 0.0, a_des, grade, adhesion)

    def _run(self, state, duration, dt, every, throttle, brake, a_des, grade, adhesion) -> Run:
        if not (dt > 0 and duration > 0 and every >= 1):
            raise ValueError("dt and duration must be > 0 and every >= 1")
        n = round(duration / dt)
        b = state.S.shape[0]

        def per_step(x):
            x = np.asarray(x, dtype=float)
            if x.ndim == 2 and x.shape != (b, n):
                raise ValueError(f"per-step inputs must have shape ({b}, {n}), got {x.shape}")
            return np.broadcast_to(x if x.ndim == 2 else np.broadcast_to(x, (b,))[:, None], (b, n))

        closed = a_des is not None
        inputs = [per_step(v) for v in (throttle, brake, a_des if closed else 0.0, grade, adhesion)]
        rec = np.empty((b, n // every, N_CH))
        _run_kernel(
            state.S,
            state.I,
            state.Q,
            state.O,
            state.C,
            *inputs,
            closed,
            dt,
            every,
            self.step_parameters(dt),
            self.lv,
            self.maps,
            self.coast,
            max(min(CARS_PER_CHUNK, -(-b // nb.get_num_threads())), 1),
            rec,
        )
        t = (np.arange(n // every) + 1) * every * dt
        return Run(t, {name: rec[:, :, k] for k, name in enumerate(CHANNELS)})


def with_slopes(xs, ys) -> np.ndarray:
    """A table for :func:`._plant.interp_both`: the values ``ys`` at knots ``xs`` (row 0)
    and the slope of the segment each knot starts (row 1; 0 at the last)."""
    xs = np.asarray(xs, dtype=float)
    ys = np.asarray(ys, dtype=float)
    return np.vstack([ys, np.append(np.diff(ys) / np.diff(xs), 0.0)])


def _derive(pv: np.ndarray) -> None:
    """Fill ``pv``'s derived columns from its parameters: what a step would otherwise
    divide by, every step."""
    wheelbase = pv[K.P_LF] + pv[K.P_LR]
    pv[K.P_INV_R] = 1.0 / pv[K.P_R]
    pv[K.P_WHEELS_MASS] = pv[K.P_MASS] + 4.0 * pv[K.P_JW] / pv[K.P_R] ** 2
    pv[K.P_FRONT_SHARE] = pv[K.P_LR] / wheelbase  # static load share of the front axle
    pv[K.P_REAR_SHARE] = pv[K.P_LF] / wheelbase
    pv[K.P_H_SHARE] = pv[K.P_H] / wheelbase  # load transfer per unit of m a
    pv[K.P_BRAKE_F] = 2.0 * pv[K.P_KF] / pv[K.P_R]  # N per MPa, both front wheels
    pv[K.P_BRAKE_R] = 2.0 * pv[K.P_KR] * pv[K.P_REAR_RATIO] / pv[K.P_R]


def _pack(p: VehicleParams):
    """Scalar parameters into one vector, maps into arrays (SI units, rad/s)."""
    pv = np.zeros(K.P_N)
    body, road, eng, tc, tr, br = (
        p.body,
        p.road,
        p.engine,
        p.torque_converter,
        p.transmission,
        p.brakes,
    )
    for idx, value in (
        (K.P_MASS, body.mass),
        (K.P_LF, body.cg_to_front_axle),
        (K.P_LR, body.cg_to_rear_axle),
        (K.P_H, body.cg_height),
        (K.P_RWD, 1.0 if body.driven_axle == "rear" else 0.0),
        (K.P_CD_A, body.drag_coefficient * body.frontal_area),
        (K.P_CRR, body.rolling_resistance),
        (K.P_MU, road.adhesion),
        (K.P_RHO, road.air_density),
        (K.P_G, road.gravity),
        (K.P_R, p.wheels.rolling_radius),
        (K.P_JW, p.wheels.spin_inertia),
        (K.P_JE, eng.inertia),
        (K.P_IDLE, eng.idle_rpm * RPM),
        (K.P_IDLE_GAIN, eng.idle_gain / RPM),
        (K.P_IDLE_MAX, eng.idle_throttle_max),
        (K.P_LIMIT, eng.limiter_rpm * RPM),
        (K.P_LOCK_SR, tc.lockup_speed_ratio),
        (K.P_LOCK_MIN, tc.lockup_min_rpm * RPM),
        (K.P_LOCK_REL, tc.lockup_release_rpm * RPM),
        (K.P_FD, tr.final_drive),
        (K.P_FD_EFF, tr.final_drive_efficiency),
        (K.P_SHIFT_T, tr.shift_time),
        (K.P_DIP, tr.shift_torque_dip),
        (K.P_MIN_SHIFT, tr.min_time_between_shifts),
        (K.P_TAU_B, br.time_constant),
        (K.P_DEAD_B, br.dead_time),
        (K.P_PMAX, br.max_pressure),
        (K.P_REAR_RATIO, br.rear_pressure_ratio),
        (K.P_KF, br.front_gain),
        (K.P_KR, br.rear_gain),
        (K.P_NGEARS, len(tr.ratios)),
        (K.P_TAU_E, eng.torque_time_constant),
        (K.P_DRAG0, tr.drag_torque[0]),
        (K.P_DRAG1, tr.drag_torque[1] / (1000.0 * RPM)),  # per 1000 rpm -> per rad/s
        (K.P_SLIP, p.wheels.peak_slip),
        (K.P_INV_LIMIT_BAND, 1.0 / (eng.limiter_band_rpm * RPM)),
        (K.P_LOCK_RATE, 1.0 / tc.lockup_time),
        (K.P_LOCK_CAP, tc.lockup_capacity),
    ):
        pv[idx] = value
    _derive(pv)

    def shift_table(rows):  # (gears - 1, throttle points) in m/s, also for a one-speed box
        shape = (len(tr.ratios) - 1, len(tr.schedule_throttle))
        return kmh_to_ms(rows).reshape(shape)

    capacity = 1.0 / np.asarray(tc.capacity_factor) ** 2
    # the capacity falls to zero at the coupling point SR = 1
    tc_sr = np.append(tc.speed_ratio, 1.0)
    tc_cap = np.append(capacity, 0.0)
    tc_tr = np.append(tc.torque_ratio, tc.torque_ratio[-1])
    flags = np.array([(K.GEAR_LOCKUP if g in tc.lockup_gears else 0)
                      | (K.GEAR_FREEWHEEL if g in tr.freewheel_gears else 0)
                      for g in range(1, len(tr.ratios) + 1)], dtype=np.int64)  # fmt: skip
    # both torque curves on the union of their knots: one search finds both (each
    # stays the same piecewise-linear curve, held flat beyond its own ends)
    eng_x = np.union1d(eng.speed_rpm, eng.closed_throttle_rpm) * RPM
    full = np.interp(eng_x, np.asarray(eng.speed_rpm) * RPM, eng.full_load)
    closed = np.interp(eng_x, np.asarray(eng.closed_throttle_rpm) * RPM, eng.closed_throttle)
    maps = (
        eng_x,
        np.vstack([with_slopes(eng_x, full), with_slopes(eng_x, closed)]),
        tc_sr,
        with_slopes(tc_sr, tc_cap),
        with_slopes(tc_sr, tc_tr),
        np.asarray(tr.ratios),
        np.asarray(tr.inertias),
        np.asarray(tr.efficiencies),
        flags,
        np.asarray(tr.schedule_throttle),
        shift_table(tr.upshift_kmh),
        shift_table(tr.downshift_kmh),
    )
    lc = p.lower_controller
    lv = np.zeros(L.L_N)
    lv[L.L_BAND], lv[L.L_KI], lv[L.L_ILIM] = lc.hysteresis, lc.integral_gain, lc.integral_limit
    lv[L.L_KP] = lc.proportional_gain
    return pv, maps, lv


# without numba's runtime: these only step arrays they are given, and with it every
# array handed to the inlined plant is reference counted at each table lookup (see
# :mod:`fuzzyacc.sim._loop`)
# cars per chunk of a parallel run (:func:`_run_kernel`): enough for consecutive steps
# to be of different cars, few enough for a chunk's states to stay in cache, and
# chunks enough for the threads to share out
CARS_PER_CHUNK = 64


@jit(_nrt=False)
def _step_batch(
    S,
    I,
    Q,
    O,
    throttle,
    brake,
    grade,
    adhesion,
    dt,
    pv,
    maps,
):
    for b in range(S.shape[0]):
        K.plant_step(
            b,
            S,
            I,
            Q,
            O,
            throttle[b],
            brake[b],
            grade[b],
            adhesion[b],
            dt,
            pv,
            maps,
        )


@jit(_nrt=False)
def _command_batch(
    a_des,
    C,
    S,
    I,
    dt,
    lv,
    pv,
    maps,
    coast,
    grade,
    adhesion,
    th,
    pb,
):
    for b in range(S.shape[0]):
        th[b], pb[b] = L.lower_step(
            b,
            a_des[b],
            C,
            S,
            I,
            dt,
            lv,
            pv,
            maps,
            coast,
            grade[b],
            adhesion[b],
        )


@jit(_nrt=False, pipeline_class=NoAlias)
def _run_chunk(ch, S, I, Q, O, C, throttle, brake, a_des, grade, adhesion, closed, dt, every,
               pv, lv, maps, coast, width, rec):  # fmt: skip
    """Cars ``ch * width`` to ``(ch + 1) * width`` over the whole run, each step over all
    of them: consecutive plant steps are then of different cars, free of each other,
    which the processor overlaps (measured: the 5 s settling of 10,000 cars 0.46 ->
    0.35 s). Its arrays are declared not to alias (:class:`.._numeric.NoAlias`; each
    is an array of its own), as :mod:`fuzzyacc.sim._loop`'s chunks."""
    n = throttle.shape[1]
    cars = S.shape[0]
    for k in range(n):
        for b in range(ch * width, min((ch + 1) * width, cars)):
            th = throttle[b, k]
            pc = brake[b, k]
            if closed:
                th, pc = L.lower_step(b, a_des[b, k], C, S, I, dt, lv, pv, maps, coast,
                                      grade[b, k], adhesion[b, k])  # fmt: skip
            K.plant_step(b, S, I, Q, O, th, pc, grade[b, k], adhesion[b, k], dt, pv, maps)
            if (k + 1) % every == 0:
                _record(rec[b, (k + 1) // every - 1], S, I, O, b, th, pc, a_des[b, k])


@jit(parallel=prange_only(), _nrt=False)
def _run_kernel(S, I, Q, O, C, throttle, brake, a_des, grade, adhesion, closed, dt, every, pv,
                lv, maps, coast, width, rec):  # fmt: skip
    """The cars in chunks of ``width`` (:func:`_run_chunk`), the chunks on the threads."""
    for ch in nb.prange(-(-S.shape[0] // width)):
        # the index signed, as in the caller's typing (one build of the chunk, not two)
        _run_chunk(np.int64(ch), S, I, Q, O, C, throttle, brake, a_des, grade, adhesion, closed, dt,
                   every, pv, lv, maps, coast, width, rec)  # fmt: skip


@jit(_nrt=False)
def _record(row, S, I, O, b, throttle_cmd, brake_cmd, a_des):
    row[0] = S[b, K.S_V]
    row[1] = S[b, K.S_X]
    row[2] = O[b, K.O_A]
    row[3] = S[b, K.S_WE] / RPM
    row[4] = I[b, K.I_GEAR]
    row[5] = O[b, K.O_SLIP]
    row[6] = I[b, K.I_LOCKED]
    row[7] = O[b, K.O_THROTTLE]
    row[8] = S[b, K.S_P]
    row[9] = O[b, K.O_T_ENGINE]
    row[10] = O[b, K.O_F_TYRE]
    row[11] = O[b, K.O_F_DRIVE]
    row[12] = O[b, K.O_F_BRAKE]
    row[13] = O[b, K.O_F_ROLL]
    row[14] = O[b, K.O_F_AERO]
    row[15] = O[b, K.O_F_GRADE]
    row[16] = O[b, K.O_F_WHEELS]
    row[17] = O[b, K.O_W_TURBINE] / RPM
    row[18] = throttle_cmd
    row[19] = brake_cmd
    row[20] = a_des
