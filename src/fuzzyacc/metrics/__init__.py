"""Metrics of closed-loop runs: safety, comfort and tracking figures per scenario."""

from .run import METRIC_KEYS, run_metrics, smoothed_acceleration

__all__ = ["METRIC_KEYS", "run_metrics", "smoothed_acceleration"]
