"""Figures and reports: the only layer that imports matplotlib."""
