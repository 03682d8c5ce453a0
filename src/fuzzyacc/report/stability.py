"""The string-stability analysis's figure: the car-to-car gain against frequency."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure


def bode(curves: dict, title: str) -> Figure:
    """Magnitude (dB) and phase (deg) of each curve (label -> (w rad/s, G(jw))), the
    0 dB line marked: above it the string amplifies."""
    fig = Figure(figsize=(7.5, 6))
    mag, phase = fig.subplots(2, 1, sharex=True)
    for label, (w, g) in curves.items():
        hz = np.asarray(w) / (2 * np.pi)
        mag.semilogx(hz, 20 * np.log10(np.abs(g)), label=label)
        phase.semilogx(hz, np.degrees(np.unwrap(np.angle(g))), label=label)
    mag.axhline(0.0, color="k", lw=0.8, ls="--")
    mag.set(ylabel="|V_k / V_k-1| (dB)", title=title)
    phase.set(xlabel="frequency (Hz)", ylabel="phase (deg)")
    mag.legend(fontsize=7, ncol=2)
    for ax in (mag, phase):
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    return fig
