"""The throughput figure draws what the bench measured, panel by panel."""

from __future__ import annotations

import numpy as np


def test_the_figure_carries_the_measured_points():
    from fuzzyacc.report.throughput import throughput_figure

    rate = {"1": 2e3, "100": 1.1e4, "10000": 1.2e4}
    rss = {"1": 280.0, "100": 281.0, "10000": 300.0}
    fig = throughput_figure(rate, rss, {0.1: 2e5, 0.01: 2e4}, {"35": 1.2e4, "70": 1.1e4},
                            {"25": 1.6e4, "50": 1.1e4})  # fmt: skip
    ours, memory = fig.axes[0].get_lines()[0], fig.axes[1].get_lines()[0]
    np.testing.assert_array_equal(ours.get_xdata(), [1, 100, 10000])
    np.testing.assert_array_equal(ours.get_ydata(), list(rate.values()))
    np.testing.assert_array_equal(memory.get_ydata(), list(rss.values()))
    levels = sorted(ln.get_ydata()[0] for ln in fig.axes[0].get_lines()[1:])
    assert levels == [2e4, 5e4, 2e5]  # SUMO's two steps and the goal
