"""The common path in a few calls: load a scenario, simulate it, score it, plot it.

>>> import fuzzyacc
>>> scenario = fuzzyacc.load_scenario("paper-fc-cutin")
>>> runs = fuzzyacc.simulate([scenario])
>>> fuzzyacc.score(runs, scenario)["min_gap_m"]      # doctest: +SKIP
>>> fuzzyacc.plot(runs, scenario).savefig("cutin.png")  # doctest: +SKIP
"""

from __future__ import annotations

import numpy as np

from .control.settings import DEFAULT_PROFILE
from .errors import FuzzyaccError


def load_scenario(spec, seed: int | None = None):
    """One scenario, by built-in name or file.

    Parameters
    ----------
    spec : str or path
        A built-in scenario's name (``fuzzyacc list scenarios``) or a scenario file.
    seed : int, optional
        Overrides the file's run seed (its ranges and the radar's noise).

    Returns
    -------
    Scenario
        Validated, in SI units. A group or folder names several scenarios:
        ``fuzzyacc.scenario.library.resolve`` gives them all.
    """
    from .scenario.library import resolve

    found = resolve(str(spec), seed=seed)
    if len(found) != 1:
        raise FuzzyaccError(f"{spec}: names {len(found)} scenarios, not one (resolve() "
                            "gives them all)")  # fmt: skip
    return found[0][0]


def _rows(runs, scenario):
    if "scenario" in runs and (runs["scenario"] != scenario.name).any():
        runs = runs[runs["scenario"] == scenario.name]
    if not len(runs):
        raise FuzzyaccError(f"runs: no rows of scenario {scenario.name!r}")
    return runs


def score(runs, scenario, profile: str = DEFAULT_PROFILE, settings=None) -> dict:
    """Every figure of one scenario's run, as ``fuzzyacc suite --json`` writes them.

    Parameters
    ----------
    runs : pandas.DataFrame
        What ``simulate`` returned (its rows of other scenarios are left out).
    scenario : Scenario
        The scenario whose run to score.
    profile : str
        The saturation profile the run used where the scenario names none.
    settings : ACCSettings, optional
        The settings the run used (their profiles' limits); the shipped ones by default.

    Returns
    -------
    dict
        Tracking (speeds, settling, overshoot), safety (minimum gap and time gap, time to
        collision, collision and takeover-request times), ISO 15622 comfort checks and
        the verdicts ``safety_pass`` and ``iso_pass``: plain floats, ints, bools, str,
        None (a figure that does not apply) and lists (the takeover requests' times).
    """
    from .control.saturation import load_profiles
    from .control.settings import load_settings
    from .metrics.suite import score as suite_score

    profiles = load_profiles(settings or load_settings())
    got = suite_score(_rows(runs, scenario), scenario, profiles, profile)
    return {k: v.item() if isinstance(v, np.generic) else v for k, v in got.items()}


def plot(runs, scenario, title: str | None = None, profile: str = DEFAULT_PROFILE):
    """A figure of one scenario's run.

    Parameters
    ----------
    runs : pandas.DataFrame
        What ``simulate`` returned.
    scenario : Scenario
        The scenario whose run to plot.
    title : str, optional
        The figure's title (the scenario's name by default).
    profile : str
        The saturation profile whose limits are drawn, where the scenario names none.

    Returns
    -------
    matplotlib.figure.Figure
        Speeds, acceleration with its command and limits, gap with the safe distance,
        and the ACC's mode and the gear.
    """
    from .control.saturation import load_profiles
    from .control.settings import load_settings
    from .report.run import run_figure

    limits = load_profiles(load_settings())[scenario.profile or profile]
    return run_figure(_rows(runs, scenario), scenario, title or scenario.name, limits,
                      mode_gear=True)  # fmt: skip
