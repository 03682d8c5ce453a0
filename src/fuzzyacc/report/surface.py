"""Plot of fuzzy control surfaces.

Figures are built with :class:`matplotlib.figure.Figure` directly, so no pyplot state
or GUI backend is touched: they render headless and display in notebooks alike.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..atomic import atomic_path
from ..fuzzy.surface import Surface


def plot_surface(surface: Surface, title: str = "") -> Figure:
    """One 3-D panel per output of the surface, each with its colour bar."""
    names = list(surface.z)
    fig = Figure(figsize=(4.2 * len(names), 4.0))
    gx, gy = np.meshgrid(surface.x, surface.y)
    for k, name in enumerate(names):
        ax = fig.add_subplot(1, len(names), k + 1, projection="3d")
        mesh = ax.plot_surface(gx, gy, surface.z[name], cmap="viridis", linewidth=0,
                               antialiased=True)  # fmt: skip
        fig.colorbar(mesh, ax=ax, shrink=0.6, pad=0.1, label=name)
        ax.set_xlabel(surface.x_name)
        ax.set_ylabel(surface.y_name)
        ax.set_title(name)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def save_surface(surface: Surface, path, title: str = "") -> None:
    """Write the surface plot (PNG, SVG or PDF by the file's suffix)."""
    with atomic_path(path) as tmp:
        plot_surface(surface, title).savefig(tmp, dpi=120)
