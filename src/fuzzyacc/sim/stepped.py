"""The closed loop stepped from Python around any controller.

Each control step calls the compiled sensing half of the whole-run kernel (vehicles,
radar with its noise, dropouts and latency), the controller's ``step``, then the
compiled acting half (record, lower controller, plant): the same code as
:func:`.closed_loop.run_arrays`, with the controller in between a Python object. It is
how the peers (:mod:`fuzzyacc.control.registry`) run on our car, and it times them.
A controller that names per-step figures of its own in ``channels`` (the MPC's slack
and solver failures) has them recorded too.
"""

from __future__ import annotations

import copy
import time

import numpy as np

from ..control.settings import DEFAULT_PROFILE
from ._loop import U_DSAFE, U_FOLLOW, U_HOLD, U_N, act_step
from .closed_loop import Batch
from .sensing import Sensing


def run_stepped(
    scenarios,
    controller: str = "fuzzy-pid",
    control_dt: float = 0.02,
    profile: str = DEFAULT_PROFILE,
    car=None,
    every: int = 1,
    settings=None,
    ahead=None,
):
    """Run the batch with ``controller`` (a name of
    :func:`fuzzyacc.control.registry.names`, or a :class:`fuzzyacc.control.base.Controller`
    made for this batch, as :func:`~fuzzyacc.control.registry.make_controller` makes
    them); returns ``(t, rec, extra, cost)``: ``t`` and ``rec`` as
    :func:`.closed_loop.run_arrays`'s, ``extra`` the controller's own ``channels``
    (name: (B, N) array), ``cost`` the mean wall time of the controller's step per car
    (s): the time of its calls over their number and the batch's cars."""
    named = isinstance(controller, str)
    bt = Batch(scenarios, control_dt, profile, controller if named else None, car, every,
               settings, ahead)  # fmt: skip
    if named and bt.controller is None:
        raise ValueError("settings: the stepped loop takes one settings for the batch")
    controller = bt.controller if named else controller
    b = bt.rec.shape[0]
    sensing = Sensing(bt)
    W = sensing.W
    U = np.zeros((U_N, b))
    extra = {k: np.full(bt.rec.shape[:2], np.nan) for k in getattr(controller, "channels", ())}
    s, car = bt.state, bt.car
    pv = car.step_parameters(bt.dt)
    spent = 0.0
    warm = copy.deepcopy(controller)  # compiled on first use: a copy takes that step
    for i in range(bt.n):
        sensed = sensing.step(i)
        sensing.limit_speed(controller)
        if warm is not None:
            warm.step(*sensed)
            warm = None
        start = time.perf_counter()
        a_des = controller.step(*sensed)
        spent += time.perf_counter() - start
        U[U_DSAFE] = controller.d_safe
        U[U_FOLLOW] = controller.following
        U[U_HOLD] = controller.holding
        if i % every == 0:
            for k, rows in extra.items():
                rows[:, i // every] = getattr(controller, k)
        act_step(i, s.S, s.I, s.Q, s.O, s.C, W, U, np.ascontiguousarray(a_des, dtype=float),
                 *bt.road, bt.sub, bt.dt, pv, car.lv, car.maps, car.coast, every,
                 bt.rec)  # fmt: skip
    return bt.t(), bt.rec, extra, spent / max(bt.n * b, 1)
