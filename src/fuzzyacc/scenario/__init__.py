"""Scenarios: lead vehicles, the radar, and the built-in tests (the paper's four)."""
