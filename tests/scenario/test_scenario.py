"""Scenario.vehicles: the lead first, then the others, and how many there are."""

from fuzzyacc.scenario.scenario import OtherVehicle, Scenario


def test_vehicles_are_the_lead_then_the_others():
    others = [OtherVehicle([0.0], [20.0], 40.0, 5.0, 30.0, "a"), OtherVehicle([0.0], [15.0], -1.0)]
    s = Scenario("x", 60.0, 20.0, 25.0, [0.0, 10.0], [20.0, 10.0], 30.0, 0.0, 50.0, others=others)
    cars = s.vehicles()
    assert s.n_vehicles == len(cars) == 3
    lead = cars[0]
    assert (lead.times, lead.speeds, lead.gap0, lead.t_in, lead.t_out, lead.name) == (
        [0.0, 10.0],
        [20.0, 10.0],
        30.0,
        0.0,
        50.0,
        "lead",
    )
    assert cars[1:] == others


def test_a_scenario_without_others_has_its_lead_only():
    s = Scenario("cruise", 30.0, 20.0, 25.0)
    assert s.n_vehicles == len(s.vehicles()) == 1
