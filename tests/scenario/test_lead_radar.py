"""Lead vehicles and the radar."""

import numpy as np
import pytest

from fuzzyacc.scenario.lead import Lead
from fuzzyacc.scenario.radar import NO_TARGET, radar


def test_lead_distance_is_exact_for_a_piecewise_linear_profile():
    lead = Lead(
        np.array([[0.0, 10.0, 20.0]]),
        np.array([[10.0, 20.0, 20.0]]),
        np.array([30.0]),
        np.array([0.0]),
        np.array([np.inf]),
    )
    assert lead.distance(10.0)[0] == pytest.approx(150.0)  # trapezoid 0-10 s
    assert lead.distance(25.0)[0] == pytest.approx(150.0 + 15 * 20.0)  # held after the knots
    assert lead.speed(5.0)[0] == pytest.approx(15.0)


def test_radar_reports_no_target_out_of_range_or_absent():
    rng, rate = radar([50.0, 200.0, 20.0], [1.0, 2.0, 3.0], [True, True, False])
    np.testing.assert_array_equal(rng, [50.0, NO_TARGET, NO_TARGET])
    np.testing.assert_array_equal(rate, [1.0, 0.0, 0.0])
