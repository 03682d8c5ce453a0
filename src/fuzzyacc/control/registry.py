"""The controllers by name: one registry, every command and sweep reads it.

A controller is registered once, by name, with how to build it for a batch from a
:class:`.base.Context` (set speeds, control step, saturation profile, safe-distance
policy, time-gap settings, the ACC's settings) and whether the compiled closed loop
can run it. Built in:

- ``fuzzy-pid``: the paper's ACC (:class:`.acc.ACC`), compiled;
- ``pid``: the same ACC with its gain scheduling off (the base gains), compiled;
- ``sumo-acc``, ``idm``: the peer laws of :mod:`.peers`;
- ``mpc``: the openpilot-style MPC (:mod:`.mpc`).

Every command goes to the same lower controller and plant. The peers' commands are
clipped to the saturation profile's acceleration limits (the ACC applies its profile
itself, jerk limit included; the MPC keeps them as constraints). Every controller
takes the drivers' time-gap setting; the scenario's safe-distance policy is the ACC's
own module, which the peers replace with their published spacing laws (docs/peers.md).

Adding a controller is one class meeting :class:`.base.Controller` and one call::

    register("my-law", lambda ctx: MyLaw(ctx.set_speed, ctx.dt, ctx.limits))
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import did_you_mean, has_module, require
from .acc import ACC
from .base import Context, Controller
from .peers import IDM, SumoACC
from .settings import DEFAULT_PROFILE


@dataclass(frozen=True)
class ControllerSpec:
    """A registered controller: its ``name``, ``build(context) -> controller``, whether
    it is ``compiled`` (an :class:`.acc.ACC`, whose arrays the compiled closed loop
    steps; any other runs in the loop stepped from Python), a one-line ``summary``, and
    the ``extra`` (``pip install 'fuzzyacc[extra]'``) holding the ``modules`` it needs."""

    name: str
    build: Callable[[Context], Controller]
    compiled: bool = False
    summary: str = ""
    extra: str = ""
    modules: tuple[str, ...] = ()

    @property
    def installed(self) -> bool:
        """Whether the modules it needs can be imported."""
        return all(has_module(m) for m in self.modules)


_REGISTRY: dict[str, ControllerSpec] = {}


def register(name: str, build: Callable[[Context], Controller], *, compiled: bool = False,
             summary: str = "", extra: str = "",
             modules: tuple[str, ...] = ()) -> ControllerSpec:  # fmt: skip
    """Register (or replace) controller ``name``; returns its spec."""
    spec = ControllerSpec(name, build, compiled, summary, extra, modules)
    _REGISTRY[name] = spec
    return spec


def unregister(name: str) -> None:
    """Remove controller ``name`` (a controller registered for a while, as in a test)."""
    _REGISTRY.pop(name, None)


def names() -> tuple[str, ...]:
    """The registered controllers' names, in the order registered."""
    return tuple(_REGISTRY)


def installed() -> tuple[str, ...]:
    """The registered controllers whose optional dependencies are installed."""
    return tuple(n for n, spec in _REGISTRY.items() if spec.installed)


def unknown(name: str, where: str = "controller") -> str:
    """The message for a name that is not registered, with the nearest one."""
    hint = did_you_mean(name, names())
    return f"{where}: unknown controller {name!r}{hint}; one of {', '.join(names())}"


def controller_spec(name: str) -> ControllerSpec:
    """The spec of controller ``name``; ValueError naming the known ones otherwise."""
    if name not in _REGISTRY:
        raise ValueError(unknown(name))
    return _REGISTRY[name]


def make_controller(name: str, set_speed, dt: float, profile: str = DEFAULT_PROFILE,
                    policy="constant-time-gap", time_gap=None,
                    settings=None) -> Controller:  # fmt: skip
    """Controller ``name`` for a batch of cars (the fields of :class:`.base.Context`)."""
    set_speed = np.atleast_1d(np.asarray(set_speed, dtype=float))
    return controller_spec(name).build(Context(set_speed, dt, profile, policy, time_gap, settings))


class Clipped:
    """A peer law whose commands are held within ``[a_min, a_max]`` (m/s²)."""

    def __init__(self, law, a_min: float, a_max: float):
        self.law, self.a_min, self.a_max = law, a_min, a_max

    def step(self, radar_range, range_rate, speed, acceleration) -> np.ndarray:
        a = self.law.step(radar_range, range_rate, speed, acceleration)
        return np.clip(a, self.a_min, self.a_max)

    @property
    def d_safe(self) -> np.ndarray:
        return self.law.d_safe

    @property
    def following(self) -> np.ndarray:
        return self.law.following

    @property
    def holding(self) -> np.ndarray:
        return self.law.holding

    @property
    def set_speed(self) -> np.ndarray:
        """The law's set speeds (B,) m/s, which the loop lowers for bends."""
        return self.law.set_speed


def _acc(scheduled: bool) -> Callable[[Context], ACC]:
    def build(c: Context) -> ACC:
        return ACC(c.set_speed, c.dt, c.profile, c.policy, scheduled, c.settings, c.time_gap)

    return build


def _law(cls) -> Callable[[Context], Clipped]:
    def build(c: Context) -> Clipped:
        return Clipped(cls(c.set_speed, time_gap=c.time_gap), c.limits.a_min, c.limits.a_max)

    return build


_MPC_MODULES = ("osqp", "scipy")


def _mpc(c: Context):
    for module in _MPC_MODULES:
        require(module, "mpc", "the mpc controller")
    from .mpc import MPC

    return MPC(c.set_speed, c.dt, c.limits.a_min, c.limits.a_max, time_gap=c.time_gap)


register("fuzzy-pid", _acc(True), compiled=True, summary="the paper's fuzzy-PID ACC")
register("pid", _acc(False), compiled=True, summary="the ACC with fixed (base) gains")
register("sumo-acc", _law(SumoACC), summary="SUMO's ACC car-following model")
register("mpc", _mpc, summary="an openpilot-style longitudinal MPC", extra="mpc",
         modules=_MPC_MODULES)  # fmt: skip
register("idm", _law(IDM), summary="the Intelligent Driver Model")
