"""The names of the figures a run is scored by (defined in :mod:`fuzzyacc.metrics.run`),
shared by the scenario files that cite published values and the metrics that compute
them."""

METRIC_KEYS = (
    "peak_speed_kmh", "min_speed_kmh", "final_speed_kmh", "time_to_target_s", "max_accel",
    "min_accel", "rms_accel", "max_jerk", "rms_jerk", "min_gap_m", "final_gap_m", "min_time_gap_s",
    "min_ttc_s", "collision", "time_of_min_speed_s", "time_back_to_target_s",
)  # fmt: skip

#: What a scenario's ``reference`` may cite: the metrics and ``lead_lag_s``.
REFERENCE_KEYS = (*METRIC_KEYS, "lead_lag_s")
