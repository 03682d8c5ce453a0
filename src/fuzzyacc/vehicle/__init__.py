"""The plant (engine, torque converter, automatic gearbox, brakes, body) and its inverse
model (the lower controller). No knowledge of ACC controllers. See ``docs/vehicle.md``."""

from .model import CHANNELS, DEFAULT_DT, Run, Vehicle, VehicleState
from .params import VehicleParams, load_vehicle, parse_vehicle

__all__ = [
    "CHANNELS",
    "DEFAULT_DT",
    "Run",
    "Vehicle",
    "VehicleParams",
    "VehicleState",
    "load_vehicle",
    "parse_vehicle",
]
