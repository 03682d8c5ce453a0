"""fuzzyacc: design, simulate and evaluate fuzzy-PID adaptive cruise control."""

__version__ = "0.1.0"
