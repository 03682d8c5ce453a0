"""Fixtures of the vehicle tests."""

import pytest

from fuzzyacc.vehicle import Vehicle


@pytest.fixture(scope="module")
def car():
    return Vehicle()
