"""The curve speed kernel against its definition: the least of the driver's set speed,
the bend's speed here, and every knot ahead's speed reached at the planned
deceleration, whichever knots the kernel stops looking at."""

import math

import numpy as np

from fuzzyacc.control import _target as T
from fuzzyacc.scenario._kernels import knot_at
from fuzzyacc.scenario.road import Curve, curvature_knots


def _by_definition(cv, xs, ks, x, v, kappa_here):
    limit = cv[T.CV_SET_SPEED]
    if kappa_here:
        limit = min(limit, math.sqrt(cv[T.CV_LATERAL] / abs(kappa_here)))
    for xk, kk in zip(xs, ks, strict=True):
        if kk and xk > x:
            room = max(xk - x - cv[T.CV_LEAD] * v, 0.0)
            limit = min(limit, math.sqrt(cv[T.CV_LATERAL] / abs(kk) + 2 * cv[T.CV_DECEL] * room))
    return limit


def test_the_curve_speed_is_the_least_over_every_knot_ahead():
    rng = np.random.default_rng(3)
    for _ in range(300):
        bends = [Curve(100.0 + 500.0 * k, float(rng.uniform(0, 200)), float(rng.uniform(15, 900)),
                       float(rng.uniform(0, 120)), bool(k % 2)) for k in range(6)]  # fmt: skip
        xs, ks = (np.array([a]) for a in curvature_knots(bends))
        cv = np.zeros((1, T.CV_N))
        columns = [T.CV_SET_SPEED, T.CV_LATERAL, T.CV_DECEL, T.CV_LEAD]
        cv[0, columns] = rng.uniform([10, 1, 0.3, 0], [45, 4, 2, 3])
        x = float(rng.uniform(-50, 3500))
        v = float(rng.uniform(0, 45))
        kappa = float(rng.choice([0.0, rng.uniform(-0.05, 0.05)]))
        k0 = knot_at(xs, 0, x, 0)
        got = T.curve_speed(cv, 0, xs, *T.bend_tables(cv, xs, ks), x, v, kappa, k0)
        assert got == _by_definition(cv[0], xs[0], ks[0], x, v, kappa)
