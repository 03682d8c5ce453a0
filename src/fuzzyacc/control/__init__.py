"""Upper controllers (cruise, following, mode switch) and their parts: PID, safe distance,
saturation profiles. Batch first: every state is an array over scenarios."""

from .pid import PID, PIDState
from .safe_distance import SAFE_DISTANCE_POLICIES, safe_distance
from .saturation import SaturationProfile, load_profiles

__all__ = ["PID", "SAFE_DISTANCE_POLICIES", "PIDState", "SaturationProfile", "load_profiles",
           "safe_distance"]  # fmt: skip
