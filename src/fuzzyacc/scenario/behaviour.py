"""How another vehicle drives, as the knots of a piecewise-linear speed profile (s, m/s):
from speed-change events, from a piecewise-constant acceleration, or held."""

from __future__ import annotations


def ramps(v0: float, changes) -> tuple[list[float], list[float]]:
    """Knots from ``v0`` and speed changes ``(at, rate, target)`` in time order: from
    ``at`` the speed moves at ``rate`` (m/s², > 0) towards ``target`` and holds there;
    a change that starts before the last one is done takes over from where it got."""
    times, speeds = [0.0], [float(v0)]
    for at, rate, target in sorted(changes):
        v_at = _speed_at(times, speeds, at)
        times, speeds = _cut(times, speeds, at, v_at)
        if target != v_at:
            times.append(at + abs(target - v_at) / rate)
            speeds.append(float(target))
    return times, speeds


def _speed_at(times, speeds, t) -> float:
    for k in range(len(times) - 1):
        if times[k] <= t <= times[k + 1]:
            w = (t - times[k]) / (times[k + 1] - times[k]) if times[k + 1] > times[k] else 1.0
            return speeds[k] + w * (speeds[k + 1] - speeds[k])
    return speeds[-1]


def _cut(times, speeds, t, v):
    """The knots up to ``t``, ending with ``(t, v)``."""
    keep = [k for k, x in enumerate(times) if x < t]
    return [times[k] for k in keep] + [t], [speeds[k] for k in keep] + [v]


def accelerations(v0: float, t_s, accel, until: float) -> tuple[list[float], list[float]]:
    """Knots of a speed from ``v0`` with acceleration ``accel[k]`` (m/s²) from ``t_s[k]``
    to ``t_s[k+1]``, the last to ``until`` (s); before ``t_s[0]`` the speed holds. A
    vehicle that reaches standstill stops there; it does not reverse."""
    times, speeds = [0.0], [float(v0)]
    if t_s[0] > 0:
        times.append(float(t_s[0]))
        speeds.append(float(v0))
    ends = [*t_s[1:], max(until, t_s[-1])]
    for start, end, a in zip(t_s, ends, accel, strict=True):
        v = speeds[-1]
        stop = start + v / -a if a < 0 else end
        if stop < end:
            times += [stop, end]
            speeds += [0.0, 0.0]
        else:
            times.append(end)
            speeds.append(v + a * (end - start))
    return times, speeds
