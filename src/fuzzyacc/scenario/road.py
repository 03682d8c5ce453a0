"""The road's plan view: lanes and a curvature profile, and the centreline the radar's
geometry is computed on.

Distances along the road (stations, m) are measured along the centre of the host's
lane, which is the reference line: the host's position is its station, a vehicle's
station is where its rear is. Lateral offsets (m) are from that line, positive to the
left. Curvature (1/m, positive turning left) is piecewise linear in the station: a
straight is zero, an arc is constant, a clothoid (the transition between them) is a
linear ramp. The road is straight before its first knot and after its last.

The radar needs world positions of points on the road within its range: they come from
:func:`centreline`, the reference line's position and heading sampled every
:data:`SAMPLE_M` over the curved stretch (the kernels interpolate between samples,
:func:`.._kernels.centre_at`); a straight road has no samples at all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._road import SAMPLE_M, plan_views

__all__ = [
    "SAMPLE_M",
    "Curve",
    "Lanes",
    "centreline",
    "centrelines",
    "curvature_knots",
    "heading",
]


@dataclass(frozen=True)
class Curve:
    """A bend: an arc of ``radius`` (m, > 0) turning ``left`` or right, reached over
    the clothoid ``transition`` (m) that starts at ``start`` (m, station) and left over
    another; ``length`` (m) is that of the arc at full curvature."""

    start: float
    length: float
    radius: float
    transition: float = 0.0
    left: bool = True

    def knots(self) -> list[tuple[float, float]]:
        """(station, curvature) knots of the bend."""
        k = (1.0 if self.left else -1.0) / self.radius
        a = self.start
        b = a + self.transition
        c = b + self.length
        d = c + self.transition
        return [(a, 0.0), (b, k), (c, k), (d, 0.0)]


def curvature_knots(curves) -> tuple[list[float], list[float]]:
    """Stations and curvatures of a road of ``curves`` (in order, not overlapping): a
    single zero knot for a straight road. A bend without transitions steps its
    curvature: two knots at one station."""
    xs, ks = [0.0], [0.0]
    for curve in sorted(curves, key=lambda c: c.start):
        for x, k in curve.knots():
            if x < xs[-1]:
                raise ValueError(f"curves overlap at {x:g} m")
            if (x, k) != (xs[-1], ks[-1]):
                xs.append(float(x))
                ks.append(float(k))
    return xs, ks


def heading(xs, ks, s) -> np.ndarray:
    """Heading (rad) of the reference line at stations ``s``: the integral of the
    piecewise-linear curvature, exact (0 at the first knot)."""
    xs, ks, s = (np.asarray(a, float) for a in (xs, ks, s))
    seg = np.diff(xs)
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (ks[1:] + ks[:-1]) * seg)])
    k = np.clip(np.searchsorted(xs, s, side="right") - 1, 0, xs.size - 1)
    ds = s - xs[k]
    nxt = np.minimum(k + 1, xs.size - 1)
    span = xs[nxt] - xs[k]
    slope = np.where(span > 0, (ks[nxt] - ks[k]) / np.where(span > 0, span, 1.0), 0.0)
    slope = np.where(k == xs.size - 1, 0.0, slope)
    curv = np.where(k == xs.size - 1, 0.0, ks[k])  # straight after the last knot
    before = s < xs[0]
    return np.where(before, 0.0, theta[k] + curv * ds + 0.5 * slope * ds * ds)


def centreline(xs, ks) -> tuple[float, np.ndarray]:
    """The reference line over the curved stretch: its first station and samples
    (n, 5) of x, y (m), heading (rad) and the heading's cosine and sine every
    :data:`SAMPLE_M`; none for a straight road. The line starts at (station, 0) heading
    along x."""
    s0, _, samples = centrelines([(xs, ks)])
    return float(s0[0]), samples


def _stretch(xs: np.ndarray, ks: np.ndarray) -> tuple[float, int]:
    """The curved stretch's first station (m) and its number of samples (0: straight)."""
    curved = np.nonzero(ks != 0.0)[0]
    if curved.size == 0:
        return 0.0, 0
    s0 = xs[max(curved[0] - 1, 0)]
    s1 = xs[min(curved[-1] + 1, xs.size - 1)]
    return float(s0), int(np.ceil((s1 - s0) / SAMPLE_M)) + 1


def centrelines(roads) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`centreline` of each of ``roads`` (pairs of curvature knots ``xs, ks``), in
    one array: the first stations, the row bounds (road ``r``'s samples are rows
    ``first[r]:first[r + 1]``) and the samples, computed on all threads into the one
    array (a batch of long curved roads holds hundreds of MB of them)."""
    knots = [(np.asarray(xs, float), np.asarray(ks, float)) for xs, ks in roads]
    stretches = [_stretch(xs, ks) for xs, ks in knots]
    s0 = np.array([a for a, _ in stretches], dtype=float)
    first = np.cumsum([0] + [n for _, n in stretches]).astype(np.int64)
    knot_first = np.cumsum([0] + [xs.size for xs, _ in knots]).astype(np.int64)
    samples = np.empty((int(first[-1]), 5))
    if knots:
        flat_x, flat_k = (np.concatenate(k) for k in zip(*knots, strict=True))
        plan_views(flat_x, flat_k, knot_first, s0, first, samples)
    return s0, first, samples


@dataclass(frozen=True)
class Lanes:
    """The road's lanes: how many, how wide (m), and the host's (1 the rightmost)."""

    count: int = 1
    width: float = 3.5
    host: int = 1

    def offset(self, lane: int) -> float:
        """Lateral offset (m, left positive) of ``lane``'s centre from the host's."""
        return (lane - self.host) * self.width
