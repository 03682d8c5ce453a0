"""The surface figure renders headless and has one panel per output, each with its
colour bar."""

from fuzzyacc.fuzzy.io import builtin_engine
from fuzzyacc.fuzzy.surface import control_surface
from fuzzyacc.report.surface import plot_surface, save_surface


def test_plot_has_a_3d_panel_per_output(tmp_path):
    s = control_surface(builtin_engine("cc-liu"), points=9)
    fig = plot_surface(s, "cc")
    panels = [ax for ax in fig.axes if ax.name == "3d"]
    assert [ax.get_title() for ax in panels] == ["dKp", "dKi", "dKd"]
    bars = [ax for ax in fig.axes if ax.name != "3d"]
    assert [ax.get_ylabel() for ax in bars] == ["dKp", "dKi", "dKd"]  # a colour bar each
    save_surface(s, tmp_path / "s.png")
    assert (tmp_path / "s.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
